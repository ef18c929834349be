// The README's picture is the current build's page (tests/e2e/layout.mjs):
// the page at 1280 × 720 has the layout recorded beside
// docs/figures/page-1280x720.png when scripts/screenshot.mjs made it, and the
// picture has the recorded size. A layout change without a new picture fails
// here; `node scripts/screenshot.mjs` (after the release build) makes both anew.
import { existsSync } from 'node:fs';
import { join } from 'node:path';
import { ROOT, assert, open, shot, test } from './harness.mjs';
import { SHOT, differences, layout, pngSize, recorded, settle } from './layout.mjs';

test('the README screenshot is current: size, and the layout boxes of the page at 1280 × 720', async () => {
  const png = join(ROOT, SHOT.png);
  assert(existsSync(png), `${SHOT.png} is missing: run node scripts/screenshot.mjs`);
  const want = recorded(ROOT);
  const size = pngSize(png);
  assert(size.width === want.image.width && size.height === want.image.height,
    `${SHOT.png} is ${size.width} × ${size.height}, the sidecar says ${want.image.width} × ${want.image.height}`);
  assert(size.width === SHOT.width * want.viewport.dpr && size.height === SHOT.height * want.viewport.dpr,
    `${SHOT.png} is ${size.width} × ${size.height}, not the ${SHOT.width} × ${SHOT.height} viewport`);
  assert(want.query === SHOT.query, `the sidecar was made of ?${want.query}, not ?${SHOT.query}`);
  const page = await open(SHOT.query, { viewport: { width: SHOT.width, height: SHOT.height } });
  await settle(page);
  const now = await layout(page);
  await shot(page, 'readme-screenshot-now');
  const diff = differences(want, now);
  assert(diff.length === 0,
    `the page's layout at ${SHOT.width} × ${SHOT.height} is not the one of ${SHOT.png} ` +
    `(run node scripts/screenshot.mjs after the release build and commit both files):\n  ${diff.join('\n  ')}`);
  await page._close();
});
