// The README's picture of the page (docs/figures/page-1280x720.png) and what
// is recorded beside it (page-1280x720.json): the viewport, the image's size
// and the layout boxes of the page's parts. scripts/screenshot.mjs makes both
// from the release build; tests/e2e/screenshot.test.mjs re-renders the current
// build at the same size and fails when its boxes differ from the recorded
// ones, so a layout change needs a new picture. (Not a pixel compare: the
// stage animates.)
import { readFileSync } from 'node:fs';
import { join } from 'node:path';

/** The picture: viewport (CSS px, device pixel ratio 1), the page's URL query, the files. */
export const SHOT = {
  width: 1280,
  height: 720,
  query: '',
  png: 'docs/figures/page-1280x720.png',
  json: 'docs/figures/page-1280x720.json',
};

/** The parts whose boxes are recorded (every panel, shown or not, and what frames them). */
export const PARTS = {
  header: 'header.bar',
  notice: '#notice',
  lesson: '#lesson',
  main: 'main.layout',
  controls: '.controls',
  sliders: '#alpha',
  readouts: '.readouts',
  stagePanel: '.stage-panel',
  stage: '#stage',
  plotsPanel: '.plots-panel',
  plots: '#plots',
  pattern: '.pattern-panel',
  map: '.map-panel',
  returnmap: '.returnmap-panel',
  branches: '.branches-panel',
  footer: 'footer',
};

/**
 * What is compared of each part: [x, y, width, height], but for the parts
 * whose height grows while the workers fill the return map (its legend and
 * the fixed points in words below it) only x, y and width, and for the parts
 * below it only the column (x, width); of the document, its width.
 */
export const COMPARED = { main: [0, 1, 2], returnmap: [0, 1, 2], branches: [0, 2], footer: [0, 2] };
const ALL_OF_BOX = [0, 1, 2, 3];

/** How far (CSS px) a recorded box may move before the picture counts as stale. */
export const TOLERANCE_PX = 1;

/**
 * Waits until the page shows its fixed point (the readouts are filled, so
 * the layout has settled), its fonts are loaded and it has walked `ms`.
 */
export async function settle(page, ms = 1500) {
  await page.waitForFunction(() => {
    const s = document.querySelector('#fp')?.dataset.stable;
    return s && s !== 'pending' && s !== 'unknown';
  }, null, { timeout: 30000 });
  await page.evaluate(() => document.fonts.ready.then(() => undefined));
  await page.waitForTimeout(ms);
  for (let i = 0; i < 2; i++) await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r())));
}

/** The layout now: viewport, document size and each part's box [x, y, width, height] (page px, rounded). */
export async function layout(page) {
  return page.evaluate((parts) => {
    const r = (v) => Math.round(v * 10) / 10;
    const boxes = {};
    for (const [name, sel] of Object.entries(parts)) {
      const e = document.querySelector(sel);
      if (!e) { boxes[name] = null; continue; }
      const b = e.getBoundingClientRect();
      boxes[name] = [r(b.x + scrollX), r(b.y + scrollY), r(b.width), r(b.height)];
    }
    const d = document.documentElement;
    return {
      viewport: { width: innerWidth, height: innerHeight, dpr: devicePixelRatio },
      document: { width: d.scrollWidth, height: d.scrollHeight },
      boxes,
    };
  }, PARTS);
}

/** Width and height of a PNG file (its IHDR chunk). */
export function pngSize(path) {
  const b = readFileSync(path);
  const signature = '89504e470d0a1a0a';
  if (b.subarray(0, 8).toString('hex') !== signature || b.subarray(12, 16).toString('latin1') !== 'IHDR') {
    throw new Error(`${path} is not a PNG`);
  }
  return { width: b.readUInt32BE(16), height: b.readUInt32BE(20) };
}

/** What differs between a recorded layout and the current one, in words (empty: none). */
export function differences(recorded, now, tol = TOLERANCE_PX) {
  const out = [];
  for (const k of ['width', 'height', 'dpr']) {
    if (recorded.viewport[k] !== now.viewport[k]) out.push(`viewport ${k}: recorded ${recorded.viewport[k]}, now ${now.viewport[k]}`);
  }
  if (Math.abs(recorded.document.width - now.document.width) > tol) {
    out.push(`document width: recorded ${recorded.document.width}, now ${now.document.width}`);
  }
  const names = new Set([...Object.keys(recorded.boxes), ...Object.keys(now.boxes)]);
  for (const name of names) {
    const [a, b] = [recorded.boxes[name], now.boxes[name]];
    if (!a || !b) {
      if (a !== b) out.push(`${name}: recorded ${JSON.stringify(a ?? null)}, now ${JSON.stringify(b ?? null)}`);
      continue;
    }
    const compared = COMPARED[name] ?? ALL_OF_BOX;
    if (compared.some((i) => Math.abs(a[i] - b[i]) > tol)) {
      const which = compared.map((i) => 'xywh'[i]).join('');
      out.push(`${name} [x, y, w, h] (${which} compared): recorded ${JSON.stringify(a)}, now ${JSON.stringify(b)}`);
    }
  }
  return out;
}

/** The recorded sidecar (under the repository's `root`). */
export function recorded(root) {
  return JSON.parse(readFileSync(join(root, SHOT.json), 'utf8'));
}
