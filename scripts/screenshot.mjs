// The README's picture of the page, made from the real release build:
//
//   trunk build --release --public-url ./ && node scripts/screenshot.mjs
//
// serves dist/ on loopback (tests/e2e/serve.mjs), opens it in headless
// Chromium (Debian's /usr/bin/chromium, driven by playwright-core from
// tests/e2e/node_modules, with the e2e harness's flags) at 1280 × 720,
// waits for the fixed point and a moment of walking, and writes
// docs/figures/page-1280x720.png and its sidecar page-1280x720.json: the
// viewport, the image's size and the layout boxes of the page's parts
// (tests/e2e/layout.mjs). tests/e2e/screenshot.test.mjs re-renders the
// current build and fails when the layout no longer matches the sidecar:
// then run this script again and commit both files.
//
// Environment: BSLIP_DIST (default dist/), CHROMIUM (default /usr/bin/chromium).
import { execFileSync } from 'node:child_process';
import { existsSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { serve } from '../tests/e2e/serve.mjs';
import { SHOT, layout, pngSize, settle } from '../tests/e2e/layout.mjs';

const ROOT = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const DIST = process.env.BSLIP_DIST || join(ROOT, 'dist');
const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
if (!existsSync(join(DIST, 'index.html'))) {
  console.error(`no ${join(DIST, 'index.html')}: run \`trunk build --release --public-url ./\` first`);
  process.exit(2);
}
const require = createRequire(join(ROOT, 'tests/e2e/package.json'));
const { chromium } = require('playwright-core');

const browser = await chromium.launch({
  executablePath: CHROMIUM,
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
    '--disable-component-update', '--disable-sync', '--disable-dev-shm-usage'],
});
const server = await serve(DIST, '/');
try {
  const context = await browser.newContext({ viewport: { width: SHOT.width, height: SHOT.height }, deviceScaleFactor: 1 });
  const page = await context.newPage();
  await page.goto(server.url + SHOT.query);
  await settle(page);
  const png = join(ROOT, SHOT.png);
  await page.screenshot({ path: png });
  const now = await layout(page);
  let commit = null;
  try {
    commit = execFileSync('git', ['-C', ROOT, 'rev-parse', '--short', 'HEAD'], { encoding: 'utf8' }).trim();
  } catch { /* not a git checkout */ }
  const sidecar = {
    made_by: 'node scripts/screenshot.mjs (from the release build in dist/)',
    commit,
    browser: `chromium ${browser.version()}`,
    query: SHOT.query,
    image: pngSize(png),
    ...now,
  };
  writeFileSync(join(ROOT, SHOT.json), JSON.stringify(sidecar, null, 1) + '\n');
  console.log(`wrote ${SHOT.png} (${sidecar.image.width} × ${sidecar.image.height}) and ${SHOT.json}`);
} finally {
  await server.close();
  await browser.close();
}
