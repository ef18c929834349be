// End-to-end tests of guided lessons without a server: the built-in paper
// lesson (www/lessons/paper.json, embedded by the build) opened from disk in
// dist/index.html and in dist/bslip.html alone in an empty folder, with no
// fetch and no request beyond the allowed ones; a lecturer's lesson file
// from disk, refused with a notice that says it needs the page served.
import { assert, open, test, errors, openPages, browser, DIST, ROOT, inLanguage } from './harness.mjs';
import { serve } from './serve.mjs';
import { copyFileSync, mkdirSync, mkdtempSync, readdirSync, readFileSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';

// The paper's lesson as an English page shows it (its texts are per language).
const PAPER = inLanguage(JSON.parse(readFileSync(join(ROOT, 'www/lessons/paper.json'), 'utf8')), 'en');
const PRESET_ALPHA = { A: '69.00', B: '73.00', C: '76.50', running: '68.00' };

/** Waits until scene `n` of the paper lesson shows with its preset's α0; returns what the page shows. */
async function sceneShown(page, n, where) {
  const want = PAPER.scenes[n - 1];
  const alpha = PRESET_ALPHA[/preset=([A-Za-z]+)/.exec(want.set)[1]];
  await page.waitForFunction(([n, title, alpha]) => {
    const sec = document.getElementById('lesson');
    return sec.dataset.scene === `${n}` && document.getElementById('lesson-scene').textContent === title
      && document.getElementById('alpha-num').value === alpha;
  }, [n, want.title, alpha], { timeout: 20000 }).catch(() => {});
  const s = await page.evaluate(() => ({
    scene: document.getElementById('lesson').dataset.scene,
    error: document.getElementById('lesson').dataset.error,
    title: document.getElementById('lesson-scene').textContent,
    text: [...document.querySelectorAll('#lesson-text p')].map((p) => p.textContent),
    question: document.getElementById('lesson-question').textContent,
    params: ['alpha-num', 'k-num', 'energy-num'].map((id) => document.getElementById(id).value),
    shown: [...document.querySelectorAll('[data-panel]')].filter((e) => getComputedStyle(e).display !== 'none').map((e) => e.dataset.panel),
    url: location.search,
  }));
  assert(s.scene === `${n}` && s.title === want.title, `${where}: scene ${s.scene} "${s.title}" (error: ${s.error}), expected ${n} "${want.title}"`);
  assert(JSON.stringify(s.text) === JSON.stringify(want.text) && s.question === want.question, `${where}: the text of scene ${n}: ${JSON.stringify(s.text)}`);
  assert(s.params[0] === alpha, `${where}: α0 ${s.params[0]}, expected ${alpha}`);
  assert(JSON.stringify([...s.shown].sort()) === JSON.stringify(want.panels.split(',').sort()), `${where}: panels ${s.shown} vs ${want.panels}`);
  assert(new URLSearchParams(s.url).get('scene') === `${n}`, `${where}: URL ${s.url}`);
  return s;
}

/** Scene 3 shows, Next moves to scene 4 and its parameters (preset B → A). */
async function sceneThreeThenNext(page, where) {
  const three = await sceneShown(page, 3, `${where}, scene=3`);
  await page.click('#lesson-next');
  const four = await sceneShown(page, 4, `${where}, Next`);
  assert(JSON.stringify(three.params) !== JSON.stringify(four.params), `${where}: Next changes the parameters: ${three.params} → ${four.params}`);
}

/** The requests of `page` that are neither under `allowed` (a file: URL prefix) nor blob: or data:. */
const outside = (page, allowed) => page._requests.filter((u) => !(u.startsWith(allowed) || u.startsWith('blob:') || u.startsWith('data:')));

test('offline lesson: dist/index.html?lesson=paper&scene=3 from disk shows the scene, Next moves on, no fetch', async () => {
  const errorsBefore = errors.length;
  const page = await open('?lesson=paper&scene=3', { file: true });
  await sceneThreeThenNext(page, 'index.html from disk');
  const dist = pathToFileURL(DIST).href + '/';
  assert(outside(page, dist).length === 0, `requests beyond dist/, blob: and data:: ${outside(page, dist)}`);
  const json = page._requests.filter((u) => /\.json\b/.test(u));
  assert(json.length === 0, `the built-in lesson is read from no file: ${json}`);
  await page._close();
  const mine = errors.slice(errorsBefore);
  assert(mine.length === 0, `console errors: ${mine}`);
});

test('offline lesson: bslip.html?lesson=paper&scene=3 alone in an empty folder, no request beyond the file', async () => {
  const dir = mkdtempSync(join(tmpdir(), 'bslip-lesson-single-'));
  try {
    const file = join(dir, 'bslip.html');
    copyFileSync(join(DIST, 'bslip.html'), file);
    assert(readdirSync(dir).length === 1, 'the folder holds the one file');
    const self = pathToFileURL(file).href;
    const errorsBefore = errors.length;
    const page = await open('?lesson=paper&scene=3', { file });
    await sceneThreeThenNext(page, 'bslip.html');
    // PageDown, as in the lecture hall's clicker.
    await page.keyboard.press('PageDown');
    await sceneShown(page, 5, 'bslip.html, PageDown');
    assert(outside(page, self).length === 0, `requests beyond the file, blob: and data:: ${outside(page, self)}`);
    assert(page._requests.filter((u) => u.startsWith('file:')).length === 1, `the file itself, once: ${page._requests.filter((u) => u.startsWith('file:'))}`);
    await page._close();
    // Without lesson= the inline lesson does not run.
    const plain = await open('?preset=B', { file });
    await plain.waitForFunction(() => document.getElementById('alpha-num').value === '73.00', null, { timeout: 20000 });
    assert(await plain.evaluate(() => document.getElementById('lesson').hidden && !document.querySelector('.lesson-highlight')), 'bslip.html?preset=B shows no lesson');
    await plain._close();
    const mine = errors.slice(errorsBefore);
    assert(mine.length === 0, `console errors: ${mine}`);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});

test("offline lesson: a lecturer's lesson file from disk is refused with a notice that the page must be served", async () => {
  // The build with a lecturer's lesson beside it, opened from disk.
  const dir = mkdtempSync(join(tmpdir(), 'bslip-lesson-disk-'));
  try {
    for (const f of readdirSync(DIST)) symlinkSync(join(DIST, f), join(dir, f));
    const mine = { lesson: 1, title: 'Mine', scenes: [{ title: 'One', set: 'alpha=71', text: ['First.'], question: 'Why?' }] };
    writeFileSync(join(dir, 'mine.json'), JSON.stringify(mine));
    const errorsBefore = errors.length;
    for (const [html, q] of [['index.html', '?lesson=mine.json'], ['bslip.html', '?lesson=mine.json&scene=1'], ['index.html', '?lesson=mine']]) {
      const page = await open(q, { file: join(dir, html) });
      const where = `${html}${q} from disk`;
      await page.waitForFunction(() => document.getElementById('lesson').dataset.error, null, { timeout: 20000 }).catch(() => {});
      const shown = await page.evaluate(() => ({
        error: document.getElementById('lesson').dataset.error,
        hidden: document.getElementById('lesson').hidden,
        text: document.querySelector('#lesson-text [role=alert]')?.textContent,
        scene: document.getElementById('lesson').dataset.scene,
      }));
      const name = new URLSearchParams(q).get('lesson');
      const want = new RegExp(`^lesson ${name.replace('.', '\\.')}: opened from disk \\(file://\\), this page cannot read lesson files: serve the folder over HTTP .* lesson=paper is built in and works from disk`);
      assert(!shown.hidden && want.test(shown.text || '') && shown.error === shown.text && shown.scene === undefined, `${where}: ${JSON.stringify(shown)}`);
      const read = page._requests.filter((u) => u.split('?')[0].includes('mine'));
      assert(read.length === 0, `${where}: no attempt to read the file: ${read}`);
      await page._close();
    }
    const mineErrors = errors.slice(errorsBefore);
    assert(mineErrors.length === 0, `console errors: ${mineErrors}`);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});

test('offline lesson: served, the built-in lesson=paper is not fetched either', async () => {
  const page = await open('?lesson=paper&scene=2');
  await sceneShown(page, 2, 'served');
  const json = page._requests.filter((u) => /\.json\b/.test(u));
  assert(json.length === 0, `requests for lesson files: ${json}`);
  assert(page._requests.some((u) => u.endsWith('/bslip-lesson.js')), `the lesson script is loaded: ${page._requests}`);
  await page._close();
  // Only lesson pages load it.
  const plain = await open('?preset=B');
  await plain.waitForFunction(() => document.getElementById('alpha-num').value === '73.00', null, { timeout: 20000 });
  await plain.waitForTimeout(500);
  assert(!plain._requests.some((u) => u.includes('lesson')), `a page without lesson= loads no lesson: ${plain._requests}`);
  assert(await plain.evaluate(() => document.getElementById('lesson').hidden), 'no lesson shown');
  await plain._close();
});

test("lesson: a scene's out-of-range value is noticed once, its messages are not answered back and forth", async () => {
  // A lecturer's lesson beside the build whose scene sets k = 1 N/m.
  const dir = mkdtempSync(join(tmpdir(), 'bslip-lesson-clamp-'));
  const srv = await (async () => {
    for (const f of readdirSync(DIST)) symlinkSync(join(DIST, f), join(dir, f));
    const lesson = { lesson: 1, title: 'Clamped', scenes: [{ title: 'Soft', set: 'preset=A&k=1', text: ['Too soft.'], question: 'Why?' }] };
    writeFileSync(join(dir, 'clamp.json'), JSON.stringify(lesson));
    return serve(dir);
  })();
  const context = await browser.newContext({ viewport: { width: 1400, height: 1000 } });
  try {
    await context.addInitScript(() => {
      window.bslipTestMessages = [];
      addEventListener('message', (e) => window.bslipTestMessages.push(e.data && e.data.type));
    });
    const page = await context.newPage();
    page.on('console', (m) => { if (m.type() === 'error') errors.push(`${page.url()}: console error: ${m.text()}`); });
    page.on('pageerror', (e) => errors.push(`${page.url()}: page error: ${e.message}`));
    page._close = async () => {};
    openPages.push(page);
    await page.goto(`${srv.url}?lesson=clamp.json`);
    await page.waitForFunction(() => document.getElementById('lesson-scene').textContent === 'Soft'
      && document.getElementById('notice-list').textContent.includes('k = 1 is outside 2000–60000 N/m: using 2000'), null, { timeout: 20000 });
    await page.waitForTimeout(1000);
    const seen = await page.evaluate(() => window.bslipTestMessages);
    // The scene's own messages (preset, set, panels), and no replies.
    assert(seen.length <= 4 && !seen.includes('bslip:error'), `message events on the page: ${seen.length}: ${seen.slice(0, 8)}`);
    assert(await page.inputValue('#k-num') === '2.00', `k clamped to 2 kN/m: ${await page.inputValue('#k-num')}`);
    openPages.splice(openPages.indexOf(page), 1);
  } finally {
    await context.close();
    await srv.close();
    rmSync(dir, { recursive: true, force: true });
  }
});

test('offline lesson: a slide deck opened from disk embeds bslip.html?lesson=paper&scene=4&embed=1', async () => {
  const dir = mkdtempSync(join(tmpdir(), 'bslip-lesson-deck-'));
  try {
    mkdirSync(join(dir, 'bslip'));
    copyFileSync(join(DIST, 'bslip.html'), join(dir, 'bslip', 'bslip.html'));
    const deck = join(dir, 'deck.html');
    writeFileSync(deck, '<!DOCTYPE html><title>deck</title><link rel="icon" href="data:,">'
      + '<iframe src="bslip/bslip.html?lesson=paper&scene=4&embed=1" width="1300" height="900" title="bslip"></iframe>');
    const errorsBefore = errors.length;
    const page = await open('', { file: deck });
    await page.waitForFunction(() => frames.length === 1, null, { timeout: 10000 });
    const frame = page.frames().find((f) => f.url().includes('bslip.html'));
    await sceneShown(frame, 4, 'bslip.html in a deck from disk');
    await frame.click('#lesson-next');
    await sceneShown(frame, 5, 'bslip.html in a deck from disk, Next');
    const root = pathToFileURL(dir).href + '/';
    assert(outside(page, root).length === 0, `requests beyond the deck's folder, blob: and data:: ${outside(page, root)}`);
    await page._close();
    const mine = errors.slice(errorsBefore);
    assert(mine.length === 0, `console errors: ${mine}`);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});
