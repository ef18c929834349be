// Text that fits in any font (issue 18, item 2): on every canvas, every
// label drawn (fillText), measured where it is drawn (measureText's ink box,
// through the canvas transform, so rotated titles too), lies inside its
// canvas and overlaps no other label of the same drawing; in the default,
// projector and present layouts at 1280 × 720, 901 × 600 and 390 × 844, in
// each engine (each engine's own fonts). And k̂, whose hat is drawn, not a
// combining character (which WebKit puts on the k's stem): MathML's
// accent, which each engine places over its base.
import { assert, open, fpReady, shot, test, report, ALL, ENGINE } from './harness.mjs';

/**
 * Records the text boxes of each canvas's latest drawing in
 * window.bslipTextBoxes[id]: a drawing starts with a fill of the whole
 * canvas (its background), which empties the canvas's list.
 */
function textBoxes() {
  window.bslipTextBoxes = {};
  const P = CanvasRenderingContext2D.prototype;
  const fillText = P.fillText, fillRect = P.fillRect;
  window.bslipSwatches = {};
  P.fillRect = function (x, y, w, h) {
    const c = this.canvas;
    if (x <= 0 && y <= 0 && x + w >= c.width && y + h >= c.height) {
      window.bslipTextBoxes[c.id] = [];
      window.bslipSwatches[c.id] = [];
    }
    // A legend's swatch: a filled square of 10 to 40 device px.
    const tf = this.getTransform();
    if (c.id && w === h && w >= 10 && w <= 40 && tf.b === 0 && tf.c === 0) {
      (window.bslipSwatches[c.id] ??= []).push({ x0: tf.a * x + tf.e, y0: tf.d * y + tf.f, x1: tf.a * (x + w) + tf.e, y1: tf.d * (y + h) + tf.f });
    }
    return fillRect.call(this, x, y, w, h);
  };
  P.fillText = function (t, x, y, ...rest) {
    const text = String(t);
    const list = (window.bslipTextBoxes[this.canvas.id] ??= []);
    if (text.trim() !== '' && list.length < 2000) {
      const m = this.measureText(text);
      const l = x - m.actualBoundingBoxLeft, r = x + m.actualBoundingBoxRight;
      const top = y - m.actualBoundingBoxAscent, bottom = y + m.actualBoundingBoxDescent;
      const tf = this.getTransform();
      const pts = [[l, top], [r, top], [l, bottom], [r, bottom]].map(([px, py]) => [tf.a * px + tf.c * py + tf.e, tf.b * px + tf.d * py + tf.f]);
      const xs = pts.map((p) => p[0]), ys = pts.map((p) => p[1]);
      list.push({ t: text, x0: Math.min(...xs), x1: Math.max(...xs), y0: Math.min(...ys), y1: Math.max(...ys), font: this.font });
    }
    return fillText.call(this, t, x, y, ...rest);
  };
}

/**
 * The problems of the shown canvases' latest drawings: a label crossing its
 * canvas's edge, two labels overlapping (by more than `slack` device px on
 * both axes), a legend's swatch without its words.
 */
function textProblems(slack) {
  const out = [];
  for (const c of document.querySelectorAll('canvas')) {
    if (c.clientWidth === 0 || c.clientHeight === 0) continue;
    const boxes = window.bslipTextBoxes[c.id] || [];
    const f = (b) => `"${b.t}" [${b.x0.toFixed(1)}, ${b.x1.toFixed(1)}] × [${b.y0.toFixed(1)}, ${b.y1.toFixed(1)}]`;
    for (const b of boxes) {
      if (b.x0 < -slack || b.y0 < -slack || b.x1 > c.width + slack || b.y1 > c.height + slack) {
        out.push(`#${c.id} (${c.width} × ${c.height}): ${f(b)} crosses the edge`);
      }
    }
    // Every swatch names what it stands for: a label starts right of it
    // (within twice its size) on its row.
    for (const sw of window.bslipSwatches?.[c.id] || []) {
      const size = sw.x1 - sw.x0;
      const named = boxes.some((b) => b.x0 >= sw.x1 - slack && b.x0 <= sw.x1 + 2 * size && b.y1 > sw.y0 && b.y0 < sw.y1);
      if (!named) out.push(`#${c.id}: the swatch at [${sw.x0.toFixed(1)}, ${sw.y0.toFixed(1)}] has no words beside it`);
    }
    for (let i = 0; i < boxes.length; i++) {
      for (let j = i + 1; j < boxes.length; j++) {
        const a = boxes[i], b = boxes[j];
        const w = Math.min(a.x1, b.x1) - Math.max(a.x0, b.x0), h = Math.min(a.y1, b.y1) - Math.max(a.y0, b.y0);
        if (w > slack && h > slack) out.push(`#${c.id}: ${f(a)} overlaps ${f(b)}`);
      }
    }
  }
  return out;
}

/**
 * The text problems of `page`'s shown canvases once each has its text (the
 * map's legend once its coarse grid is in, the return map once its basin
 * is), and the labels counted on each (`counted`); asserts that every shown
 * canvas drew text.
 */
async function canvasText(page, what) {
  await page.waitForFunction(() => {
    const shown = (id) => (document.getElementById(id)?.clientWidth ?? 0) > 0;
    const p = window.bslipPerf;
    return (!shown('map') || (p && p.mapCoarseMs > 0)) && (!shown('returnmap') || document.getElementById('returnmap').dataset.complete === 'true');
  }, null, { timeout: 60000 });
  await page.waitForTimeout(800);
  const found = await page.evaluate(textProblems, 0.5);
  const counted = await page.evaluate(() => Object.fromEntries(Object.entries(window.bslipTextBoxes).map(([id, l]) => [id, l.length])));
  const shownCanvases = await page.evaluate(() => [...document.querySelectorAll('canvas')].filter((c) => c.clientWidth > 0).map((c) => c.id));
  for (const id of shownCanvases) assert(counted[id] > 0, `${what}: no text recorded on #${id}`);
  return { found, counted };
}

const LAYOUTS = { default: '', projector: '&theme=projector', present: '&layout=present' };
const VIEWPORTS = [{ width: 1280, height: 720 }, { width: 901, height: 600 }, { width: 390, height: 844 }];

// One load per layout, at the narrowest size; the wider ones by resizing
// the page, which refits and redraws every canvas (its list of boxes is
// emptied first, so a canvas not redrawn has none and fails the check).
// In WebKit a load per size: once a page is loaded, MiniBrowser's window
// does not shrink its viewport below 447 px (its toolbar), and growing it
// failed once on a fresh clone's run (the viewport not 901 or 1280 px
// within 15 s).
test('text: no canvas label overlaps another or crosses its canvas, in the default, projector and present layouts at 1280 × 720, 901 × 600 and 390 × 844', async () => {
  const problems = [];
  const seen = {};
  for (const [layout, q] of Object.entries(LAYOUTS)) {
    const sizes = [...VIEWPORTS].sort((a, b) => a.width - b.width);
    let page;
    for (const viewport of sizes) {
      const what = `${layout} ${viewport.width} × ${viewport.height}`;
      if (page && ENGINE !== 'webkit') {
        await page.evaluate(() => { window.bslipTextBoxes = {}; });
        await page.setViewportSize(viewport);
        await page.waitForFunction((w) => window.innerWidth === w, viewport.width, { timeout: 15000 });
      } else {
        if (page) await page._close();
        page = await open(`?preset=A${q}`, { viewport, init: textBoxes });
      }
      await fpReady(page).catch(async (e) => {
        await shot(page, `text-${layout}-${viewport.width}x${viewport.height}-no-fixed-point`);
        throw new Error(`${what}: ${e.message}`);
      });
      const { found, counted } = await canvasText(page, what);
      seen[what] = counted;
      problems.push(...found.map((p) => `${what}: ${p}`));
      if (found.length) await shot(page, `text-${layout}-${viewport.width}x${viewport.height}`);
    }
    await page._close();
  }
  report.textBoxes = { engine: ENGINE, labels: seen, problems: problems.length };
  assert(problems.length === 0, `${problems.length} text problems:\n    ${problems.slice(0, 40).join('\n    ')}`);
}, { engines: ALL });

// Long words must not break the layout (issue 21): the same check in every
// language at 1280 × 720 and 390 × 844, the default layout, in each engine.
// One load per size, in German (the longest words, and the words chosen at
// the page's start); then each other language by a host's bslip:set
// {lang}, which redraws every canvas (its list of boxes is emptied first,
// so a canvas left in the old words has none and fails the check). With a
// load per language this test took 138 s of WebKit's 323 s and ran in
// Chromium and Firefox only; so it takes 39 s in WebKit.
const LANGS = ['de', 'en', 'es', 'fr', 'pt-BR', 'zh-Hans'];
test('text: no canvas label overlaps another or crosses its canvas in any language, at 1280 × 720 and 390 × 844', async () => {
  const problems = [];
  const seen = {};
  for (const viewport of [VIEWPORTS[0], VIEWPORTS[2]]) {
    const page = await open(`?preset=A&lang=${LANGS[0]}`, { viewport, init: textBoxes });
    for (const [i, lang] of LANGS.entries()) {
      const what = `${lang} ${viewport.width} × ${viewport.height}`;
      if (i > 0) {
        await page.evaluate((lang) => {
          window.bslipTextBoxes = {};
          window.postMessage({ type: 'bslip:set', version: 1, params: { lang } }, location.origin);
        }, lang);
      }
      await page.waitForFunction((l) => document.documentElement.lang === l, lang, { timeout: 15000 });
      await fpReady(page);
      const { found, counted } = await canvasText(page, what);
      seen[what] = counted;
      // The page's own boxes: no control's text wider than its box.
      const clipped = await page.evaluate(() => [...document.querySelectorAll('button, label, dt, legend, select, h2, .rm-title')]
        .filter((e) => e.offsetParent !== null && !e.closest('.visually-hidden') && e.clientWidth > 1 && e.scrollWidth > e.clientWidth + 1)
        .map((e) => `<${e.tagName.toLowerCase()}${e.id ? ' #' + e.id : ''}> "${e.textContent.trim().slice(0, 40)}" ${e.scrollWidth} > ${e.clientWidth}`));
      const wide = await page.evaluate(() => document.documentElement.scrollWidth > window.innerWidth + 1 ? [`the page scrolls sideways: ${document.documentElement.scrollWidth} > ${window.innerWidth}`] : []);
      const all = [...found, ...clipped, ...wide];
      problems.push(...all.map((p) => `${what}: ${p}`));
      if (all.length) await shot(page, `text-lang-${lang}-${viewport.width}x${viewport.height}`);
    }
    await page._close();
  }
  report.textBoxesLangs = { engine: ENGINE, labels: seen, problems: problems.length };
  assert(problems.length === 0, `${problems.length} text problems:\n    ${problems.slice(0, 40).join('\n    ')}`);
}, { engines: ALL });

test('text: the hat of k̂ is drawn centred over the k, not a combining character', async () => {
  const page = await open('?preset=A', { viewport: { width: 1280, height: 720 } });
  await fpReady(page);
  const m = await page.evaluate(() => {
    const box = document.querySelector('.dimless');
    const text = box.textContent;
    // MathML's accent over a base: <mover accent="true"><mi>k</mi><mo>^</mo></mover>.
    const hat = box.querySelector('mover');
    if (!hat || hat.children.length !== 2) return { text, combining: /\u0302/.test(text) };
    const k = hat.children[0].getBoundingClientRect();
    const mark = hat.children[1].getBoundingClientRect();
    return { text, combining: /\u0302/.test(text), k: [k.left, k.right, k.top, k.bottom], mark: [mark.left, mark.right, mark.top, mark.bottom] };
  });
  assert(!m.combining, `k̂ is written with a combining circumflex (U+0302): "${m.text}"`);
  assert(m.k && m.mark, `no drawn hat in "${m.text}"`);
  const [kl, kr, kt] = m.k, [ml, mr, , mb] = m.mark;
  const centre = (ml + mr) / 2;
  assert(centre > kl + 0.25 * (kr - kl) && centre < kr - 0.25 * (kr - kl), `the hat (${ml}–${mr}) is not over the middle of the k (${kl}–${kr})`);
  assert(mb <= kt + 0.6 * (m.k[3] - kt), `the hat (bottom ${mb}) is not above the k's body (top ${kt})`);
  report.kHat = m;
  await page._close();
}, { engines: ALL });
