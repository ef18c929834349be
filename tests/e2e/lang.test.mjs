// End-to-end tests of the page's languages (issue 21): at lang=de no
// English word of the catalogue is left in the page (the DOM's text and
// attributes, and every canvas's drawn text, recorded at fillText); the
// readouts' numbers in German (decimal comma); a switch of language at run
// time changes the words only (the simulated time, the parameters and the
// panels stay); a host's bslip:set {lang}; bslip.html from disk in German.
import { assert, open, fpReady, readouts, parseFp, shot, test, report, DIST, ROOT, near, frames } from './harness.mjs';
import { copyFileSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

/** Every text of a catalogue file (values, attributes, variants), without placeables. */
function catalogueTexts(tag) {
  const src = readFileSync(join(ROOT, 'www/locales', `${tag}.ftl`), 'utf8');
  const out = [];
  for (const line of src.split('\n')) {
    if (/^\s*#/.test(line) || !line.trim()) continue;
    let t = line.replace(/^[a-z][a-z0-9-]*\s*=\s*/, '').replace(/^\s*\.[a-z-]+\s*=\s*/, '').replace(/^\s*\*?\[[^\]]*\]\s*/, '');
    t = t.replace(/\{[^}]*\}/g, ' ').replace(/<\/?[a-z]+>/g, ' ');
    out.push(t);
  }
  return out;
}

/** The words (letters only, 4 or more) of `texts`. */
const wordsOf = (texts) => new Set(texts.join(' ').split(/[^A-Za-zÀ-ÿ]+/).filter((w) => w.length >= 4).map((w) => w.toLowerCase()));

/**
 * The English catalogue's words that German does not use as well
 * (Worker, Projektor… are both): a page in German shows none of them.
 */
function englishOnly() {
  const de = wordsOf(catalogueTexts('de'));
  return [...wordsOf(catalogueTexts('en'))].filter((w) => !de.has(w));
}

/** Records every canvas's drawn text (fillText) in window.bslipDrawn[id] (the latest drawing). */
function recordText() {
  window.bslipDrawn = {};
  const P = CanvasRenderingContext2D.prototype;
  const fillText = P.fillText, fillRect = P.fillRect;
  P.fillRect = function (x, y, w, h) {
    const c = this.canvas;
    if (x <= 0 && y <= 0 && x + w >= c.width && y + h >= c.height) window.bslipDrawn[c.id] = [];
    return fillRect.call(this, x, y, w, h);
  };
  P.fillText = function (t, ...rest) {
    (window.bslipDrawn[this.canvas.id] ??= []).push(String(t));
    return fillText.call(this, t, ...rest);
  };
}

/** The page's visible text, its titles and ARIA labels, and the canvases' drawn text. */
function pageTexts() {
  const out = [];
  const walk = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
  for (let n = walk.nextNode(); n; n = walk.nextNode()) {
    const el = n.parentElement;
    if (!el || el.closest('noscript, script, style, [hidden]')) continue;
    out.push({ where: `<${el.tagName.toLowerCase()}${el.id ? ' #' + el.id : ''}>`, t: n.textContent });
  }
  for (const el of document.querySelectorAll('[title], [aria-label]')) {
    for (const a of ['title', 'aria-label']) if (el.hasAttribute(a)) out.push({ where: `${a} of #${el.id || el.tagName}`, t: el.getAttribute(a) });
  }
  out.push({ where: 'document.title', t: document.title });
  for (const [id, list] of Object.entries(window.bslipDrawn || {})) for (const t of list) out.push({ where: `canvas #${id}`, t });
  return out;
}

/** The English words left in `texts`. */
function english(texts, words) {
  const bad = new Set(words);
  const found = [];
  for (const { where, t } of texts) {
    for (const w of t.split(/[^A-Za-zÀ-ÿ]+/)) {
      if (w.length >= 4 && bad.has(w.toLowerCase())) found.push(`${where}: "${w}" in "${t.trim().slice(0, 100)}"`);
    }
  }
  return found;
}

/** Waits for every panel's text: the fixed point, the map's coarse grid, the basin. */
async function settled(page) {
  await fpReady(page);
  await page.waitForFunction(() => {
    const p = window.bslipPerf;
    return p && p.mapCoarseMs > 0 && document.getElementById('returnmap').dataset.complete === 'true';
  }, null, { timeout: 90000 });
  await page.waitForTimeout(800);
}

test('lang=de: no English word of the catalogue is left in the page, its attributes or its canvases', async () => {
  const words = englishOnly();
  assert(words.length > 200, `only ${words.length} English-only words`);
  const page = await open('?preset=A&lang=de', { viewport: { width: 1400, height: 1000 }, init: recordText });
  await page.waitForFunction(() => document.documentElement.lang === 'de', null, { timeout: 15000 });
  await settled(page);
  // The help dialog and the share box too.
  await page.click('#help-toggle');
  await frames(page);
  const texts = await page.evaluate(pageTexts);
  const canvases = texts.filter((t) => t.where.startsWith('canvas')).length;
  assert(canvases > 40, `only ${canvases} canvas texts recorded`);
  const left = english(texts, words);
  // The canvases' numbers are German's too: no decimal point (the stance
  // pattern's and the branches' tick labels were plotters' own).
  const points = texts.filter((t) => t.where.startsWith('canvas') && /\d\.\d/.test(t.t)).map((t) => `${t.where}: "${t.t}"`);
  left.push(...points);
  report.langDe = { texts: texts.length, canvasTexts: canvases, englishLeft: left.length - points.length, decimalPoints: points.length };
  if (left.length) await shot(page, 'lang-de-english-left');
  await page._close();
  assert(left.length === 0, `${left.length} English words or decimal points at lang=de:\n    ${left.slice(0, 40).join('\n    ')}`);
});

test('lang=de: the readouts write numbers with a decimal comma; the share link keeps lang= and points', async () => {
  const page = await open('?preset=A&lang=de');
  await page.waitForFunction(() => document.documentElement.lang === 'de', null, { timeout: 15000 });
  const r = await fpReady(page);
  assert(/^Δx\* = [+−]?0,\d{4} m, y\* = 0,9\d{3} m$/.test(r.fp), `fixed point at lang=de: ${r.fp}`);
  assert(/^\d+,\d{2}$/.test(r.kHat) && /^\d,\d{3}$/.test(r.eHat), `k̂ ${r.kHat}, Ês ${r.eHat}`);
  assert(/0,\d{4}/.test(r.eigen) && !/\d\.\d/.test(r.eigen), `eigenvalues at lang=de: ${r.eigen}`);
  const y = parseFp(r.fp).y;
  near(y, 0.97, 0.01, 'y* read back through the comma');
  // The share link: decimal points, and the language.
  await page.click('#share');
  const link = await page.inputValue('#share-text');
  assert(/[?&]alpha=69(&|$)/.test(link) && /[?&]lang=de(&|$)/.test(link) && !/\d,\d/.test(link), `share link ${link}`);
  await page._close();
});

test('a language switch at run time keeps the simulated time, the parameters and the panels', async () => {
  const page = await open('?preset=A&alpha=68.5&panels=controls,readouts,stage,plots,pattern');
  await fpReady(page);
  await page.waitForTimeout(600);
  await page.click('#play'); // pause
  await page.click('#step-event');
  await page.click('#step-event');
  await frames(page, 3);
  const before = await readouts(page);
  const panels = () => page.evaluate(() => [...document.querySelectorAll('[data-panel]')].filter((e) => !e.classList.contains('hidden-panel')).map((e) => e.dataset.panel).join(','));
  const shownBefore = await panels();
  assert(!before.playing && before.time > 0, `paused run ${JSON.stringify(before)}`);
  await page.selectOption('#lang', 'de');
  await page.waitForFunction(() => document.documentElement.lang === 'de' && document.querySelector('[data-i18n=param-alpha]').textContent === 'Anstellwinkel' && /[0-9],[0-9]/.test(document.getElementById('fp').textContent), null, { timeout: 15000 });
  await frames(page, 3);
  const after = await readouts(page);
  assert(after.time === before.time, `simulated time ${before.time} → ${after.time}`);
  assert(after.alpha === before.alpha && after.k === before.k && after.energy === before.energy, `parameters ${before.alpha} ${before.k} ${before.energy} → ${after.alpha} ${after.k} ${after.energy}`);
  assert(!after.playing, 'still paused');
  assert((await panels()) === shownBefore, `panels ${shownBefore} → ${await panels()}`);
  near(parseFp(after.fp).y, parseFp(before.fp).y, 1e-12, 'the same fixed point');
  assert(after.fp !== before.fp && after.stability !== before.stability, `words changed: ${before.stability} → ${after.stability}`);
  // A host's bslip:set {lang} does the same, and back to English.
  await page.evaluate(() => window.postMessage({ type: 'bslip:set', version: 1, params: { lang: 'en' } }, location.origin));
  await page.waitForFunction(() => document.documentElement.lang === 'en' && document.getElementById('stability').textContent === 'stable', null, { timeout: 15000 });
  const back = await readouts(page);
  assert(back.time === before.time && back.fp === before.fp && back.alpha === before.alpha, `back in English: ${JSON.stringify(back)} vs ${JSON.stringify(before)}`);
  await page._close();
});

test('bslip.html from disk in German works offline: the words, the numbers, no request', async () => {
  const dir = mkdtempSync(join(tmpdir(), 'bslip-lang-'));
  try {
    const file = join(dir, 'bslip.html');
    copyFileSync(join(DIST, 'bslip.html'), file);
    const page = await open('?preset=A&lang=de', { file });
    await page.waitForFunction(() => document.documentElement.lang === 'de', null, { timeout: 15000 });
    const r = await fpReady(page);
    assert(/y\* = 0,9\d{3} m/.test(r.fp) && r.stability === 'stabil', `bslip.html at lang=de: ${r.fp}, ${r.stability}`);
    const label = await page.textContent('[data-i18n=param-alpha]');
    assert(label === 'Anstellwinkel', `α0's label: ${label}`);
    const others = page._requests.filter((u) => !u.startsWith('blob:') && !u.startsWith('data:') && u.split('?')[0] !== page.url().split('?')[0]);
    assert(others.length === 0, `requests: ${others.join(', ')}`);
    await page._close();
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});
