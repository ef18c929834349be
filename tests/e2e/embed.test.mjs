// End-to-end tests of embedding (issue #10, docs/embedding.md): host pages
// on their own loopback origin with <bslip-lab> elements and raw iframes,
// the bslip: message API both ways, origin= restriction, focus and keys,
// auto height, and the scroll of the host page.
import {
  assert, near, cliStable, cliSteps, open, openOther, fpReady, report, test, errors, openPages, server, browser, DIST, ROOT,
  ALL, ENGINE, serveDir, frameOf as frameOfPage, isHidden, inLanguage,
} from './harness.mjs';
import { mkdtempSync, readdirSync, readFileSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { serve } from './serve.mjs';
import { gzipSync } from 'node:zlib';

/**
 * Serves `files` ({name: html}) from a new loopback origin and opens
 * `files`' first page there; the page's `BSLIP` is bslip's URL. Console
 * errors and requests outside the two loopback origins fail the run.
 */
async function host(files, { viewport } = {}) {
  const dir = mkdtempSync(join(tmpdir(), 'bslip-host-'));
  writeFileSync(join(dir, 'favicon.ico'), '');
  for (const [name, html] of Object.entries(files)) writeFileSync(join(dir, name), html.replaceAll('BSLIP/', server.url));
  const srv = await serveDir(dir);
  if (ENGINE !== 'chromium') {
    // The host's page as every page of Firefox and WebKit (engines.mjs).
    const page = await openOther('', { url: srv.url + Object.keys(files)[0], viewport: viewport ?? { width: 1300, height: 900 }, close: () => srv.close() });
    page.origin = new URL(srv.url).origin;
    return page;
  }
  const context = await browser.newContext({ viewport: viewport ?? { width: 1300, height: 900 } });
  const page = await context.newPage();
  const origins = [new URL(srv.url).origin, new URL(server.url).origin];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(`${page.url()}: console error: ${m.text()}`); });
  page.on('pageerror', (e) => errors.push(`${page.url()}: page error: ${e.message}`));
  page.on('dialog', async (d) => { errors.push(`${page.url()}: unexpected dialog: ${d.message()}`); await d.dismiss(); });
  page.on('request', (r) => {
    if (!origins.some((o) => r.url().startsWith(o)) && !/^(blob|data):/.test(r.url())) errors.push(`network request outside loopback: ${r.url()}`);
  });
  await page.goto(srv.url + Object.keys(files)[0]);
  page._close = async () => {
    openPages.splice(openPages.indexOf(page), 1);
    await context.close();
    await srv.close();
  };
  page.origin = origins[0];
  openPages.push(page);
  return page;
}

// Every bslip-* event of every element, in order, in window.log.
const LOG = `<script>
window.log = [];
for (const t of ['ready', 'state', 'fixed-point', 'apex', 'gait', 'resize', 'error', 'escape']) {
  document.addEventListener('bslip-' + t, (e) => log.push({ el: e.target.id, type: t, d: e.detail }), true);
}
</script>`;

const TWO_LABS = `<!DOCTYPE html><html><head><meta charset="utf-8"><title>host</title>
<script src="BSLIP/bslip-embed.js"></script>${LOG}</head><body>
<input id="notes" autofocus>
<div style="display:flex;gap:8px;align-items:flex-start">
<bslip-lab id="a" style="flex:1" alpha="69" k="14000" energy="816" autoplay height="auto"></bslip-lab>
<bslip-lab id="c" style="flex:1" alpha="76.5" k="20000" energy="816" panels="stage,readouts" autoplay height="500"></bslip-lab>
</div>
<div style="height:3000px"></div>
</body></html>`;

const events = (page, el, type) => page.evaluate(([el, type]) => log.filter((e) => e.el === el && e.type === type).map((e) => e.d), [el, type]);
async function waitEvent(page, el, type, pred = 'true', timeout = 20000) {
  try {
    await page.waitForFunction(([el, type, pred]) => log.some((e) => e.el === el && e.type === type && new Function('d', `return ${pred}`)(e.d)), [el, type, pred], { timeout });
  } catch (e) {
    const seen = await page.evaluate(() => log.map((e) => `${e.el}:${e.type}:${JSON.stringify(e.d).slice(0, 120)}`).slice(-12));
    throw new Error(`no bslip-${type} on #${el} with ${pred}; last events:\n    ${seen.join('\n    ')}`);
  }
}
const state = (page, el) => page.evaluate((el) => document.getElementById(el).state(), el);
const frameOf = (page, sel) => frameOfPage(page, `${sel} iframe`);

test('embed: two <bslip-lab> elements take attributes and set(), answer state(), and keep their events apart', async () => {
  report.embedScriptGzipBytes = gzipSync(readFileSync(join(DIST, 'bslip-embed.js')), { level: 9 }).length;
  const page = await host({ 'host.html': TWO_LABS });
  await waitEvent(page, 'a', 'ready');
  await waitEvent(page, 'c', 'ready');
  const ready = await events(page, 'a', 'ready');
  assert(ready[0].version === 1, `ready ${JSON.stringify(ready)}`);
  // Loading did not take the focus from the host's input.
  assert(await page.evaluate(() => document.activeElement.id) === 'notes', 'focus stayed on the host page');
  // The analysis of each element's parameters, as the CLI computes it.
  await waitEvent(page, 'a', 'fixed-point', 'd.fixed_point !== null');
  await waitEvent(page, 'c', 'fixed-point', 'd.fixed_point !== null');
  for (const [el, a, k] of [['a', 69, 14000], ['c', 76.5, 20000]]) {
    const fp = (await events(page, el, 'fixed-point')).at(-1);
    const ref = cliStable(a, k, 816);
    assert(fp.params.alpha === a && fp.params.k === k && fp.params.energy === 816, `${el} params ${JSON.stringify(fp.params)}`);
    near(fp.fixed_point.y, ref.y, 1e-9, `${el} y*`);
    near(fp.fixed_point.dx, ref.dx, 1e-9, `${el} dx*`);
    near(fp.fixed_point.max_abs_eigenvalue, ref.max_abs_eigenvalue, 1e-9, `${el} |λ|max`);
    assert(fp.fixed_point.stable === true, `${el} stable`);
    const s = await state(page, el);
    assert(s.type === 'bslip:state' && s.params.alpha === a && s.params.k === k, `${el} state ${JSON.stringify(s.params)}`);
    near(s.fixed_point.y, ref.y, 1e-9, `${el} state y*`);
  }
  // Apexes arrive at the element whose lab passed them: A's at A's y*, C's at C's.
  await page.waitForFunction(() => ['a', 'c'].every((el) => log.filter((e) => e.el === el && e.type === 'apex').length >= 3), null, { timeout: 20000 });
  for (const [el, a, k] of [['a', 69, 14000], ['c', 76.5, 20000]]) {
    const ref = cliStable(a, k, 816);
    const apexes = await events(page, el, 'apex');
    for (const ap of apexes) near(ap.y, ref.y, 2e-6, `${el} apex height (t = ${ap.t})`);
    const gait = (await events(page, el, 'gait')).at(-1);
    assert(gait.status === 'walking', `${el} gait ${JSON.stringify(gait)}`);
  }
  const yA = cliStable(69, 14000, 816).y, yC = cliStable(76.5, 20000, 816).y;
  assert(Math.abs(yA - yC) > 1e-3, 'the two labs walk at different heights');
  // set() on A changes A only.
  await page.evaluate(() => document.getElementById('a').set({ alpha: 70 }));
  await waitEvent(page, 'a', 'fixed-point', 'd.params.alpha === 70 && d.fixed_point !== null');
  const sA = await state(page, 'a'), sC = await state(page, 'c');
  assert(sA.params.alpha === 70 && sC.params.alpha === 76.5, `A ${sA.params.alpha}, C ${sC.params.alpha}`);
  near(sA.fixed_point.y, cliStable(70, 14000, 816).y, 1e-9, 'A y* at 70°');
  // An attribute change on C becomes bslip:set, for C only.
  await page.evaluate(() => document.getElementById('c').setAttribute('k', '19000'));
  await waitEvent(page, 'c', 'fixed-point', 'd.params.k === 19000');
  assert((await state(page, 'c')).params.k === 19000 && (await state(page, 'a')).params.k === 14000, 'k of C only');
  // The lab shows it in its own inputs.
  const frameC = await frameOf(page, '#c');
  assert(await frameC.inputValue('#k-num') === '19.00', `C's k box ${await frameC.inputValue('#k-num')}`);
  assert(await (await frameOf(page, '#a')).inputValue('#alpha-num') === '70.00', "A's α0 box");
  await page._close();
}, { engines: ALL });

test('embed: a push that fails is reported by bslip:gait; play, pause and step work', async () => {
  const page = await host({ 'host.html': TWO_LABS });
  await waitEvent(page, 'a', 'fixed-point', 'd.fixed_point !== null');
  const ref = cliStable(69, 14000, 816);
  // The CLI's step map from the pushed apex: it fails.
  const expected = cliSteps(69, 14000, 816, 0, ref.y + 0.02);
  assert(expected.failure, `the CLI says +2 cm at A fails: ${JSON.stringify(expected)}`);
  await page.evaluate(() => document.getElementById('a').push(0.02));
  await waitEvent(page, 'a', 'gait', `d.status === ${JSON.stringify(expected.failure)}`);
  const g = (await events(page, 'a', 'gait')).at(-1);
  assert(/took off|fell|turned back/.test(g.reason), `reason: ${g.reason}`);
  assert((await events(page, 'c', 'gait')).every((e) => e.status !== expected.failure), 'C did not fail');
  // Pause, then step to the next apex: the time moves to an apex and stops.
  await page.evaluate(() => document.getElementById('c').pause());
  let s = await state(page, 'c');
  assert(s.playing === false, 'paused');
  const n = (await events(page, 'c', 'apex')).length;
  await page.evaluate(() => document.getElementById('c')._post({ type: 'bslip:step', until: 'apex' }));
  await page.waitForFunction((n) => log.filter((e) => e.el === 'c' && e.type === 'apex').length === n + 1, n);
  const t1 = (await state(page, 'c')).time;
  await page.waitForTimeout(300);
  s = await state(page, 'c');
  assert(s.time === t1 && !s.playing, `still at the apex: ${t1} → ${s.time}`);
  near(s.time, (await events(page, 'c', 'apex')).at(-1).t, 1e-12, 'stopped at the apex');
  await page.evaluate(() => document.getElementById('c').play());
  await page.waitForFunction(async () => (await document.getElementById('c').state()).playing);
  await page._close();
});

test('embed: unknown types and hostile values get bslip:error; values are clamped with the page\'s notice', async () => {
  const page = await host({ 'host.html': TWO_LABS });
  await waitEvent(page, 'a', 'fixed-point');
  const post = (msg) => page.evaluate((msg) => document.getElementById('a').iframe.contentWindow.postMessage(msg, '*'), msg);
  await post({ type: 'bslip:explode', id: 'x1' });
  await waitEvent(page, 'a', 'error', "d.id === 'x1'");
  let err = (await events(page, 'a', 'error')).at(-1);
  assert(err.about === 'bslip:explode' && /^unknown type bslip:explode/.test(err.message), JSON.stringify(err));
  // Out of range: clamped, with the URL's notice, in the reply and on the page.
  await post({ type: 'bslip:set', id: 'x2', params: { alpha: 1e308, mass: 5 } });
  await waitEvent(page, 'a', 'error', "d.id === 'x2'");
  err = (await events(page, 'a', 'error')).at(-1);
  assert(err.notices.includes('alpha = 1e308 is outside 45–89 deg: using 89'), JSON.stringify(err.notices));
  assert(err.notices.some((n) => n.startsWith('ignored params.mass')), JSON.stringify(err.notices));
  assert((await state(page, 'a')).params.alpha === 89, 'alpha clamped to 89');
  const frame = await frameOf(page, '#a');
  // The reply comes first; the notice bar is written on the page's next frame.
  let notice = '';
  for (let t0 = Date.now(); Date.now() - t0 < 5000; await page.waitForTimeout(50)) {
    notice = await frame.textContent('#notice-list');
    if (notice.includes('alpha = 1e308 is outside 45–89 deg: using 89')) break;
  }
  assert(notice.includes('alpha = 1e308 is outside 45–89 deg: using 89'), `notice bar: ${notice}`);
  // Markup is text, never HTML; a wrong type changes nothing.
  const before = await state(page, 'a');
  await post({ type: 'bslip:set', id: 'x3', params: { gait: '<img src=x onerror="parent.pwned=1">', k: { valueOf: 1 } } });
  await post({ type: 'bslip:theme', id: 'x4', name: ['projector'] });
  await post({ type: 'bslip:push', id: 'x5', height: 'Infinity' });
  await waitEvent(page, 'a', 'error', "d.id === 'x5'");
  const errs = (await events(page, 'a', 'error')).filter((e) => ['x3', 'x4', 'x5'].includes(e.id));
  assert(errs.length === 3, JSON.stringify(errs));
  assert(errs[0].notices.some((n) => n.startsWith('ignored gait')) && errs[0].notices.some((n) => n.startsWith('ignored params.k')), JSON.stringify(errs[0]));
  assert(/^name: expected a string/.test(errs[1].message) && /^height: expected a number/.test(errs[2].message), JSON.stringify(errs));
  const after = await state(page, 'a');
  assert(JSON.stringify(after.params) === JSON.stringify(before.params) && after.theme === 'default', `unchanged: ${JSON.stringify(after.params)}`);
  assert(await frame.evaluate(() => document.querySelectorAll('img').length === 0 && !window.pwned), 'no markup inserted');
  // The notices are written at the page's next frame, after the reply.
  if (frame.waitForFunction) await frame.waitForFunction(() => document.getElementById('notice-list')?.textContent.includes('ignored gait: expected walking or running'), null, { timeout: 5000 }).catch(() => {});
  assert((await frame.textContent('#notice-list')).includes('ignored gait: expected walking or running'), 'the notice, as text');
  // Someone else's messages get no reply.
  const nErr = (await events(page, 'a', 'error')).length;
  await post({ type: 'reveal:slidechanged' });
  await post('bslip:play');
  await page.waitForTimeout(300);
  assert((await events(page, 'a', 'error')).length === nErr, 'no reply to messages that are not bslip:');
  await page._close();
}, { engines: ALL });

test('embed: origin= accepts only the given origin', async () => {
  // The lab accepts only the host origin given; a page elsewhere embeds it with that origin= and is ignored.
  const page = await host({
    'evil.html': `<!DOCTYPE html><html><body><iframe id="f" style="width:900px;height:600px" src="BSLIP/?embed=1&autoplay=0&origin=http://127.0.0.1:1"></iframe>
<script>window.replies = []; addEventListener('message', (e) => replies.push(e.data));</script></body></html>`,
  });
  const frame = await (await page.$('#f')).contentFrame();
  await frame.waitForFunction(() => document.getElementById('fp').dataset.stable === 'true', null, { timeout: 20000 });
  await page.evaluate(() => {
    const w = document.getElementById('f').contentWindow;
    w.postMessage({ type: 'bslip:set', params: { alpha: 72 } }, '*');
    w.postMessage({ type: 'bslip:get', id: 1 }, '*');
    w.postMessage({ type: 'bslip:explode' }, '*');
  });
  await page.waitForTimeout(500);
  assert(await frame.inputValue('#alpha-num') === '69.00', `alpha ${await frame.inputValue('#alpha-num')}`);
  const replies = await page.evaluate(() => replies);
  // Its broadcasts go to the accepted origin only, so this page hears nothing either.
  assert(replies.length === 0, `replies to another origin: ${JSON.stringify(replies)}`);
  await page._close();
  // The same page with its own origin accepted is obeyed.
  const ok = await host({
    'ok.html': `<!DOCTYPE html><html><body><iframe id="f" style="width:900px;height:600px"></iframe>
<script>window.replies = []; addEventListener('message', (e) => replies.push(e.data));
document.getElementById('f').src = 'BSLIP/?embed=1&autoplay=0&origin=' + location.origin;</script></body></html>`,
  });
  await ok.waitForFunction(() => replies.some((d) => d.type === 'bslip:ready'), null, { timeout: 20000 });
  await ok.evaluate(() => document.getElementById('f').contentWindow.postMessage({ type: 'bslip:set', params: { alpha: 72 } }, '*'));
  const f2 = await (await ok.$('#f')).contentFrame();
  await f2.waitForFunction(() => document.getElementById('alpha-num').value === '72.00');
  await ok._close();
});

test('embed: keys act only while bslip has focus, Esc hands it back with a hint, the host keeps its arrows', async () => {
  const page = await host({
    'deck.html': `<!DOCTYPE html><html><head><script src="BSLIP/bslip-embed.js"></script>${LOG}</head><body>
<button id="deck">deck</button><bslip-lab id="a" autoplay="0" height="600"></bslip-lab>
<script>window.keys = []; document.addEventListener('keydown', (e) => keys.push(e.key));</script></body></html>`,
  });
  await waitEvent(page, 'a', 'fixed-point');
  const frame = await frameOf(page, '#a');
  // The deck has focus: arrows are the host's, and bslip does not step.
  await page.focus('#deck');
  const t0 = (await state(page, 'a')).time;
  for (const k of ['ArrowRight', 'ArrowLeft', 'n', ' ']) await page.keyboard.press(k);
  assert(JSON.stringify(await page.evaluate(() => keys)) === JSON.stringify(['ArrowRight', 'ArrowLeft', 'n', ' ']), `host keys ${await page.evaluate(() => keys)}`);
  assert((await state(page, 'a')).time === t0, 'bslip ignored the keys of the host');
  assert(await frame.evaluate(() => document.getElementById('focus-hint').hidden), 'no hint while bslip is not focused');
  // Focus bslip: its keys act there, and the host hears none of them.
  await frame.click('#stage');
  await page.keyboard.press('n');
  await page.waitForFunction(async (t0) => (await document.getElementById('a').state()).time > t0, t0);
  assert(await frame.evaluate(() => !document.getElementById('focus-hint').hidden), 'the hint shows while bslip has focus');
  const hint = await frame.textContent('#focus-hint');
  assert(/Esc/.test(hint), hint);
  const nKeys = (await page.evaluate(() => keys)).length;
  // Esc: the focus goes back to the host (the element), which hears its arrows again.
  await page.keyboard.press('Escape');
  await waitEvent(page, 'a', 'escape');
  await page.waitForFunction(() => document.activeElement && document.activeElement.id === 'a');
  assert(await frame.evaluate(() => document.getElementById('focus-hint').hidden), 'the hint is gone');
  await page.keyboard.press('ArrowRight');
  const keys = await page.evaluate(() => keys);
  assert(keys.length === nKeys + 1 && keys.at(-1) === 'ArrowRight', `host keys after Esc: ${keys}`);
  await page._close();
});

test('embed: height="auto" follows the content; wheel scrolls the host; full screen is offered', async () => {
  const page = await host({ 'host.html': TWO_LABS });
  await waitEvent(page, 'a', 'resize');
  const frame = await frameOf(page, '#a');
  const sizes = async () => ({
    iframe: await page.evaluate(() => document.querySelector('#a iframe').getBoundingClientRect().height),
    content: await frame.evaluate(() => document.body.getBoundingClientRect().height),
  });
  await page.waitForFunction(() => { const d = log.filter((e) => e.el === 'a' && e.type === 'resize').at(-1)?.d; return d && Math.abs(document.querySelector('#a iframe').getBoundingClientRect().height - d.height) < 1; });
  // The content may still grow (the readouts fill when the analysis
  // arrives): the element follows within a few resize events.
  const settled = async () => {
    let s = await sizes();
    for (let i = 0; i < 50 && Math.abs(s.iframe - Math.ceil(s.content)) > 1; i++) {
      await page.waitForTimeout(100);
      s = await sizes();
    }
    return s;
  };
  let s = await settled();
  near(s.iframe, Math.ceil(s.content), 1, 'iframe height = content height');
  const tall = s.iframe;
  // Fewer panels: the content shrinks and the element follows.
  await page.evaluate(() => document.getElementById('a').panels(['stage']));
  await page.waitForFunction((tall) => document.querySelector('#a iframe').getBoundingClientRect().height < tall - 100, tall);
  s = await settled();
  near(s.iframe, Math.ceil(s.content), 1, 'after panels: iframe height = content height');
  // C has a fixed height.
  assert(await page.evaluate(() => document.querySelector('#c iframe').getBoundingClientRect().height) === 500, 'height="500"');
  // The wheel over the lab scrolls the host page (no trap).
  const box = await (await page.$('#a iframe')).boundingBox();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  const y0 = await page.evaluate(() => scrollY);
  await page.mouse.wheel(0, 400);
  await page.waitForFunction((y0) => scrollY > y0, y0);
  // A Fullscreen button in the embed (the element's iframe allows it).
  assert(await page.evaluate(() => document.querySelector('#a iframe').hasAttribute('allowfullscreen')), 'allowfullscreen');
  assert(await frame.isVisible('#fullscreen'), 'the Full screen button shows in the embed');
  await page._close();
});

// ---------------------------------------------------------------------------
// Guided scenes (lesson=…).

// The paper's lesson as an English page shows it (its texts are per language).
const PAPER = inLanguage(JSON.parse(readFileSync(join(ROOT, 'www/lessons/paper.json'), 'utf8')), 'en');
const PRESET_ALPHA = { A: '69.00', B: '73.00', C: '76.50', running: '68.00' };

async function scene(page, n) {
  const want = PAPER.scenes[n - 1];
  const preset = /preset=([A-Za-z]+)/.exec(want.set)[1];
  // The scene's messages reach the page a moment after its text.
  await page.waitForFunction(([n, alpha, panels]) => {
    const shown = [...document.querySelectorAll('[data-panel]')].filter((e) => getComputedStyle(e).display !== 'none').map((e) => e.dataset.panel);
    return document.getElementById('lesson').dataset.scene === `${n}` && document.getElementById('alpha-num').value === alpha
      && shown.sort().join() === panels.split(',').sort().join();
  }, [n, PRESET_ALPHA[preset], want.panels], { timeout: 10000 }).catch(() => {});
  return page.evaluate(() => ({
    n: +document.getElementById('lesson').dataset.scene,
    title: document.getElementById('lesson-scene').textContent,
    text: [...document.querySelectorAll('#lesson-text p')].map((p) => p.textContent),
    question: document.getElementById('lesson-question').textContent,
    highlighted: [...document.querySelectorAll('.lesson-highlight')].map((e) => e.id),
    alpha: document.getElementById('alpha-num').value,
    gait: document.getElementById('gait').value,
    shown: [...document.querySelectorAll('[data-panel]')].filter((e) => getComputedStyle(e).display !== 'none').map((e) => e.dataset.panel),
    url: location.search,
  }));
}

function expectScene(s, i, what) {
  const want = PAPER.scenes[i];
  assert(s.n === i + 1 && s.title === want.title, `${what}: scene ${s.n} "${s.title}", expected ${i + 1} "${want.title}"`);
  assert(JSON.stringify(s.text) === JSON.stringify(want.text) && s.question === want.question, `${what}: text of scene ${i + 1}`);
  assert(s.highlighted.length === 1 && s.highlighted[0] === want.try, `${what}: highlighted ${s.highlighted}`);
  const preset = /preset=([A-Za-z]+)/.exec(want.set)[1];
  assert(s.alpha === PRESET_ALPHA[preset], `${what}: α0 ${s.alpha} for preset ${preset}`);
  assert(s.gait === (preset === 'running' ? 'running' : 'walking'), `${what}: gait ${s.gait}`);
  assert(JSON.stringify([...s.shown].sort()) === JSON.stringify(want.panels.split(',').sort()), `${what}: panels ${s.shown} vs ${want.panels}`);
  assert(new URLSearchParams(s.url).get('scene') === `${i + 1}`, `${what}: URL ${s.url}`);
}

test('lesson: every scene of lesson=paper opens with its parameters, panels and text; Next, Back and keys move', async () => {
  // The paper's story: seven scenes of two to four sentences, each citing the paper and asking one question.
  assert(PAPER.scenes.length === 7, 'seven scenes');
  for (const [i, s] of PAPER.scenes.entries()) {
    assert(s.text.length >= 2 && s.text.length <= 4 && s.text.some((p) => /figure|appendix/.test(p)) && s.question.endsWith('?') && s.try, `scene ${i + 1} of paper.json`);
  }
  for (let i = 0; i < PAPER.scenes.length; i++) {
    const page = await open(`?lesson=paper&scene=${i + 1}`);
    expectScene(await scene(page, i + 1), i, `scene=${i + 1}`);
    await page._close();
  }
  const page = await open('?lesson=paper&scene=4');
  expectScene(await scene(page, 4), 3, 'opened at 4');
  await page.click('#lesson-next');
  await page.waitForFunction(() => document.getElementById('lesson').dataset.scene === '5');
  expectScene(await scene(page, 5), 4, 'Next');
  await page.keyboard.press('PageDown');
  await page.waitForFunction(() => document.getElementById('lesson').dataset.scene === '6');
  expectScene(await scene(page, 6), 5, 'PageDown');
  await page.keyboard.press(']');
  await page.waitForFunction(() => document.getElementById('lesson').dataset.scene === '7');
  expectScene(await scene(page, 7), 6, ']');
  assert(await page.isDisabled('#lesson-next'), 'Next is off at the last scene');
  await page.click('#lesson-back');
  await page.keyboard.press('PageUp');
  await page.keyboard.press('[');
  await page.keyboard.press('[');
  await page.waitForFunction(() => document.getElementById('lesson').dataset.scene === '3');
  expectScene(await scene(page, 3), 2, 'Back, PageUp, [');
  await page._close();
  // A scene out of range opens the first, with a notice.
  const out = await open('?lesson=paper&scene=99');
  expectScene(await scene(out, 1), 0, 'scene=99');
  assert((await out.textContent('#lesson-note')).includes('ignored scene: expected 1–7'), 'note for scene=99');
  // A scene's values are clamped with the page's own notice.
  const clamped = await open('?lesson=paper');
  await scene(clamped, 1);
  await clamped.evaluate(() => window.postMessage({ type: 'bslip:set', params: { k: 1 } }, location.origin));
  await clamped.waitForFunction(() => document.getElementById('notice-list').textContent.includes('k = 1 is outside 2000–60000 N/m: using 2000'));
  await clamped._close();
  await out._close();
}, { engines: ALL });

test('lesson: a repeated key counts with its last value, as in the page (lesson=, scene=; alpha=)', async () => {
  // First-wins read lesson=nonexistent and scene=5 here.
  const page = await open('?lesson=nonexistent&lesson=paper&scene=5&scene=3');
  expectScene(await scene(page, 3), 2, 'lesson=nonexistent&lesson=paper&scene=5&scene=3');
  await page._close();
  const plain = await open('?alpha=60&alpha=71&autoplay=0');
  await plain.waitForFunction(() => document.getElementById('alpha-num').value === '71.00', null, { timeout: 10000 }).catch(() => {});
  assert(await plain.inputValue('#alpha-num') === '71.00', `alpha=60&alpha=71: ${await plain.inputValue('#alpha-num')}`);
  await plain._close();
});

test('embed: origin= in upper case accepts its host; a message nested 200 deep or with a cycle gets bslip:error', async () => {
  const page = await host({
    'upper.html': `<!DOCTYPE html><html><body><iframe id="f" style="width:900px;height:600px"></iframe>
<script>window.replies = []; addEventListener('message', (e) => replies.push(e.data));
document.getElementById('f').src = 'BSLIP/?embed=1&autoplay=0&origin=' + location.origin.replace('http:', 'HTTP:');</script></body></html>`,
  });
  await page.waitForFunction(() => replies.some((d) => d.type === 'bslip:ready'), null, { timeout: 20000 });
  await page.evaluate(() => document.getElementById('f').contentWindow.postMessage({ type: 'bslip:set', params: { alpha: 72 } }, '*'));
  const frame = await (await page.$('#f')).contentFrame();
  await frame.waitForFunction(() => document.getElementById('alpha-num').value === '72.00', null, { timeout: 5000 });
  await page.evaluate(() => {
    let deep = 1;
    for (let i = 0; i < 200; i++) deep = { a: deep };
    const w = document.getElementById('f').contentWindow;
    w.postMessage({ type: 'bslip:set', id: 'deep', params: { alpha: deep } }, '*');
    const cycle = { type: 'bslip:set', id: 'cycle', params: {} };
    cycle.params.self = cycle;
    w.postMessage(cycle, '*');
  });
  await page.waitForFunction(() => {
    const errs = replies.filter((d) => d.type === 'bslip:error');
    return errs.some((d) => d.id === 'deep') && errs.some((d) => /JSON/.test(d.message));
  }, null, { timeout: 5000 }).catch(() => {});
  const errs = await page.evaluate(() => replies.filter((d) => d.type === 'bslip:error'));
  const deep = errs.find((d) => d.id === 'deep');
  assert(deep && deep.about === 'bslip:set' && /^message nested 202 levels deep: at most 16/.test(deep.message), JSON.stringify(errs));
  assert(errs.some((d) => d.about === 'bslip:set' && /cannot be written as JSON/.test(d.message)), JSON.stringify(errs));
  assert(await frame.inputValue('#alpha-num') === '72.00', 'unchanged by the refused messages');
  await page._close();
});

test('lesson: a broken lesson file names the field; files from elsewhere are refused', async () => {
  // bslip's build with two lesson files of a lecturer beside it.
  const dir = mkdtempSync(join(tmpdir(), 'bslip-lessons-'));
  for (const f of readdirSync(DIST)) symlinkSync(join(DIST, f), join(dir, f));
  const good = { lesson: 1, title: 'Mine', scenes: [{ title: 'One', set: 'alpha=71&k=15000', text: ['First.'], question: 'Why?', try: 'alpha' }] };
  writeFileSync(join(dir, 'mine.json'), JSON.stringify(good));
  writeFileSync(join(dir, 'broken.json'), JSON.stringify({ ...good, scenes: [good.scenes[0], { ...good.scenes[0], question: 5 }] }));
  writeFileSync(join(dir, 'key.json'), JSON.stringify({ ...good, scenes: [{ ...good.scenes[0], set: 'alpha=70&mass=3' }] }));
  writeFileSync(join(dir, 'syntax.json'), '{\n "lesson": 1,\n "title": "x"\n "scenes": []\n}\n');
  const srv = await serve(dir);
  const at = async (q) => {
    const context = await browser.newContext({ viewport: { width: 1400, height: 1000 } });
    const page = await context.newPage();
    page.on('request', (r) => { if (!r.url().startsWith(new URL(srv.url).origin) && !/^(blob|data):/.test(r.url())) errors.push(`network request outside loopback: ${r.url()}`); });
    page.on('pageerror', (e) => errors.push(`page error: ${e.message}`));
    await page.goto(srv.url + q);
    openPages.push(page);
    page._close = async () => { openPages.splice(openPages.indexOf(page), 1); await context.close(); };
    return page;
  };
  // The error in the lesson's place, with no scene.
  const notice = async (page, re) => {
    await page.waitForFunction((re) => new RegExp(re).test(document.getElementById('lesson').dataset.error || ''), re.source, { timeout: 10000 });
    const shown = await page.evaluate(() => ({ text: document.getElementById('lesson-text').textContent, scene: document.getElementById('lesson').dataset.scene }));
    assert(re.test(shown.text) && shown.scene === undefined, `shown: ${JSON.stringify(shown)}`);
  };
  let page = await at('?lesson=broken.json');
  await notice(page, /lesson broken\.json: scenes\[1\]\.question: expected a string/);
  await page._close();
  page = await at('?lesson=key.json');
  await notice(page, /lesson key\.json: scenes\[0\]\.set: unknown parameter "mass" \(allowed: alpha, k, energy/);
  await page._close();
  page = await at('?lesson=syntax.json');
  await notice(page, /lesson syntax\.json: not JSON \(line 4\)/);
  await page._close();
  page = await at('?lesson=https://example.org/evil.json');
  await notice(page, /only lesson files from this page's own site are allowed/);
  await page._close();
  page = await at('?lesson=mine.json');
  await page.waitForFunction(() => document.getElementById('lesson-scene').textContent === 'One');
  assert(await page.inputValue('#alpha-num') === '71.00' && await page.inputValue('#k-num') === '15.00', "the lecturer's parameters");
  await page._close();
  await srv.close();
});

// ---------------------------------------------------------------------------
// Projector legibility (theme=projector at 1280 × 720), measured on what the
// canvases draw: every fillText's font, every curve's line width, the walker.

function recordCanvas() {
  window.drawn = { text: [], strokes: [], arcs: [] };
  const P = CanvasRenderingContext2D.prototype;
  const fillText = P.fillText, stroke = P.stroke, arc = P.arc;
  const id = (ctx) => ctx.canvas.id;
  P.fillText = function (t, x, y, ...r) {
    drawn.text.push({ id: id(this), t: String(t), px: parseFloat(/([0-9.]+)px/.exec(this.font)?.[1]) / devicePixelRatio });
    if (drawn.text.length > 20000) drawn.text.splice(0, 10000);
    return fillText.call(this, t, x, y, ...r);
  };
  P.stroke = function (...a) {
    drawn.strokes.push({ id: id(this), color: this.strokeStyle, w: this.lineWidth / devicePixelRatio });
    if (drawn.strokes.length > 20000) drawn.strokes.splice(0, 10000);
    return stroke.apply(this, a);
  };
  P.arc = function (x, y, r, ...a) {
    if (id(this) === 'stage') drawn.arcs.push({ x, y, r, h: this.canvas.height });
    if (drawn.arcs.length > 2000) drawn.arcs.splice(0, 1000);
    return arc.call(this, x, y, r, ...a);
  };
}

async function legibility(query, more) {
  const page = await open(query, { viewport: { width: 1280, height: 720 }, init: recordCanvas });
  await page.waitForFunction(() => document.getElementById('fp').dataset.stable === 'true', null, { timeout: 20000 });
  // Playing, so that the canvases are drawn while recording (a paused
  // canvas is not drawn again; the embed view does not autoplay).
  await page.evaluate(() => window.postMessage({ type: 'bslip:play' }, location.origin));
  await page.waitForFunction(() => document.getElementById('play').getAttribute('aria-pressed') === 'true', null, { timeout: 5000 });
  await page.evaluate(() => { drawn.text = []; drawn.strokes = []; drawn.arcs = []; });
  await page.waitForTimeout(1500);
  const m = await page.evaluate(() => {
    const isNumber = (t) => /^[−-]?[0-9.]+$/.test(t.trim());
    const min = (a) => (a.length ? Math.min(...a) : NaN);
    const texts = (ids, pred) => drawn.text.filter((d) => ids.includes(d.id) && pred(d.t)).map((d) => d.px);
    // Curves: strokes in the series' colours (not ink, grid or shading).
    const series = ['#5ab0ff', '#ffa040', '#66ff66', '#ff77cc', '#1f5fbf', '#d2600f', '#117733', '#aa3377'];
    // The walker: in single support, the foot's disc sits on the ground and the mass's on the COM.
    let com = NaN;
    const a = drawn.arcs;
    for (let i = 1; i < a.length; i++) {
      if (a[i].r > a[i - 1].r && Math.abs(a[i].x - a[i - 1].x) < 0.2 * a[i].h) com = Math.max(com || 0, (a[i - 1].y - a[i].y) / a[i].h);
    }
    const readouts = [...document.querySelectorAll('.readouts dd')].map((e) => parseFloat(getComputedStyle(e).fontSize));
    return {
      ticks: min(texts(['plots', 'pattern'], isNumber)),
      titles: min(texts(['plots', 'pattern'], (t) => !isNumber(t) && t.length > 1)),
      curves: min(drawn.strokes.filter((s) => s.id === 'plots' && series.includes(s.color)).map((s) => s.w)),
      comHeight: com,
      readouts: min(readouts),
      // Each eigenvalue and "(|λ|max = …)" on one line: the line (top) of every character.
      eigenSplit: (() => {
        const node = document.getElementById('eigen').firstChild;
        const text = node.textContent;
        const top = (i) => { const r = document.createRange(); r.setStart(node, i); r.setEnd(node, i + 1); return Math.round(r.getBoundingClientRect().top); };
        const chunks = text.split(/, | {3}/);
        let at = 0;
        const split = [];
        for (const c of chunks) {
          const i = text.indexOf(c, at);
          at = i + c.length;
          const tops = new Set([...c].map((_, j) => top(i + j)));
          if (tops.size > 1) split.push(c);
        }
        return split;
      })(),
      eigenText: document.getElementById('eigen').textContent,
    };
  });
  if (more) Object.assign(m, await more(page));
  await page._close();
  return m;
}

test('projector: at 1280 × 720 tick labels ≥ 14 px, titles and legends ≥ 16 px, curves ≥ 2.5 px, readouts ≥ 20 px, walker ≥ 35 % of the stage', async () => {
  const q = '?preset=A&theme=projector&panels=controls,readouts,stage,plots,pattern';
  const m = await legibility(q);
  const d = await legibility('?preset=A&panels=controls,readouts,stage,plots,pattern');
  report.projector = { projector: m, default: d };
  assert(m.ticks >= 14, `tick labels ${m.ticks} px (default theme: ${d.ticks})`);
  assert(m.titles >= 16, `axis titles and legends ${m.titles} px (default: ${d.titles})`);
  assert(m.curves >= 2.5, `curves ${m.curves} px (default: ${d.curves})`);
  assert(m.readouts >= 20, `readouts ${m.readouts} px`);
  assert(m.comHeight >= 0.35, `COM height / stage height ${m.comHeight} (default: ${d.comHeight})`);
  for (const r of [m, d]) assert(r.eigenSplit.length === 0, `the eigenvalue readout "${r.eigenText}" wraps inside ${JSON.stringify(r.eigenSplit)}`);
}, { engines: ALL });

// layout=present (issue #10 part 5): the stage and the forces alone, large,
// legible from the back at 1280 × 720; Space still plays and pauses.
async function presentView(page) {
  const m = await page.evaluate(() => {
    const box = (e) => e.getBoundingClientRect();
    const shown = (e) => box(e).width > 0 && box(e).height > 0;
    const visible = [...document.querySelectorAll('header.bar, footer.foot, [data-panel]')].filter(shown).map((e) => e.dataset.panel ?? e.localName);
    const size = (id) => { const r = box(document.getElementById(id)); return { w: r.width / innerWidth, h: r.height / innerHeight }; };
    const plotTexts = [...new Set(drawn.text.filter((d) => d.id === 'plots').map((d) => d.t))];
    const plotLabel = document.getElementById('plots').getAttribute('aria-label');
    return { visible, stage: size('stage'), plot: size('plots'), plotTexts, plotLabel, scrolls: document.documentElement.scrollHeight > innerHeight + 1 };
  });
  const pressed = () => page.evaluate(() => document.getElementById('play').getAttribute('aria-pressed'));
  const before = await pressed();
  await page.mouse.click(300, 300);
  await page.keyboard.press('Space');
  await page.waitForTimeout(100);
  m.space = [before, await pressed()];
  return m;
}

test('present: layout=present at 1280 × 720 shows only the stage and the GRF plot, large, with the projector bars', async () => {
  for (const q of ['?preset=A&theme=projector&layout=present', '?preset=A&theme=projector&layout=present&embed=1']) {
    const m = await legibility(q, presentView);
    (report.present ??= {})[q] = m;
    assert(JSON.stringify(m.visible) === '["stage","plots"]', `${q}: visible ${JSON.stringify(m.visible)}`);
    assert(m.stage.w >= 0.4 && m.stage.h >= 0.8, `${q}: stage ${JSON.stringify(m.stage)} of the viewport`);
    assert(m.plot.w >= 0.4 && m.plot.h >= 0.8, `${q}: plot ${JSON.stringify(m.plot)} of the viewport`);
    assert(!m.scrolls, `${q}: the page scrolls`);
    assert(m.plotTexts.includes('GRF [bw]') && m.plotTexts.includes('time [s]') && !m.plotTexts.includes('Δy [m]'), `${q}: one plot, the forces: ${m.plotTexts}`);
    assert(/ground reaction forces/.test(m.plotLabel) && !/displacement|energies/.test(m.plotLabel), `${q}: the plots canvas is labelled ${m.plotLabel}`);
    assert(m.ticks >= 14, `${q}: tick labels ${m.ticks} px`);
    assert(m.titles >= 16, `${q}: axis titles and legends ${m.titles} px`);
    assert(m.curves >= 2.5, `${q}: curves ${m.curves} px`);
    assert(m.comHeight >= 0.35, `${q}: COM height / stage height ${m.comHeight}`);
    assert(m.space[0] !== m.space[1], `${q}: Space toggles play (${m.space})`);
  }
  const bad = await open('?layout=slides', { viewport: { width: 1280, height: 720 } });
  await bad.waitForFunction(() => document.getElementById('notice-list').textContent.includes('ignored layout: expected present or default'), null, { timeout: 10000 });
  assert(!(await bad.evaluate(() => document.body.classList.contains('present'))), 'a bad layout keeps the default layout');
  await bad._close();
}, { engines: ALL });

// A hidden canvas (50 × 50 device pixels) drawn at the projector's scale
// once left plotters an area of negative size; its arithmetic wrapped and
// the page hung (tests/plot_room.rs has the native side). Every narrow
// projector layout must keep answering and animating.
// The stage's text, where it is drawn (CSS px within the canvas, with its
// measured width), for the check that it stays clear of the Full screen button.
function stageTextHook() {
  window.stageText = [];
  const P = CanvasRenderingContext2D.prototype, fillText = P.fillText;
  P.fillText = function (t, x, y, ...r) {
    if (this.canvas.id === 'stage') {
      const k = this.canvas.width / (this.canvas.clientWidth || 1);
      stageText.push({ t: String(t), x: x / k, y: y / k, w: this.measureText(String(t)).width / k });
      if (stageText.length > 200) stageText.splice(0, 100);
    }
    return fillText.call(this, t, x, y, ...r);
  };
}

test('projector: narrow screens with few panels keep answering and animating', async () => {
  const within = (page, ms, fn) => Promise.race([page.evaluate(fn), new Promise((ok) => setTimeout(() => ok('no answer'), ms))]);
  for (const viewport of [{ width: 400, height: 800 }, { width: 360, height: 640 }]) {
    for (const q of ['panels=plots', 'panels=stage', 'panels=stage,plots', 'panels=pattern', 'layout=present', '']) {
      const what = `${viewport.width} × ${viewport.height} ?theme=projector&${q}`;
      const page = await open(`?preset=A&theme=projector&${q}`, { viewport, init: stageTextHook });
      await fpReady(page);
      const t0 = await within(page, 3000, () => document.getElementById('stage').dataset.time);
      await new Promise((ok) => setTimeout(ok, 1000));
      const t1 = await within(page, 3000, () => document.getElementById('stage').dataset.time);
      assert(t0 !== 'no answer' && t1 !== 'no answer', `${what}: the page stopped answering`);
      assert(Number(t1) > Number(t0), `${what}: the walker did not move (${t0} then ${t1})`);
      const shown = await within(page, 3000, () => [...document.querySelectorAll('canvas')]
        .filter((c) => c.clientWidth > 0).map((c) => `${c.id} ${c.clientWidth}x${c.clientHeight}`));
      assert(Array.isArray(shown) && shown.length > 0 && shown.every((s) => !/ 0x|x0$/.test(s)), `${what}: canvases ${JSON.stringify(shown)}`);
      // The clock and the phase stay clear of the Full screen button.
      const clash = await within(page, 3000, () => {
        const b = document.getElementById('fullscreen'), s = document.getElementById('stage');
        if (b.hidden || s.clientWidth === 0) return [];
        const br = b.getBoundingClientRect(), sr = s.getBoundingClientRect();
        const left = br.left - sr.left, bottom = br.bottom - sr.top;
        return stageText.slice(-20).filter((d) => d.y - 20 < bottom && d.x + d.w > left).map((d) => d.t);
      });
      assert(Array.isArray(clash) && clash.length === 0, `${what}: stage text under the Full screen button: ${JSON.stringify(clash)}`);
      // Below a short page the projector's black goes on (the root's background).
      const root = await within(page, 3000, () => getComputedStyle(document.documentElement).backgroundColor);
      assert(root === 'rgb(0, 0, 0)', `${what}: the page below the content is ${root}`);
      await page._close();
    }
  }
});

test('panels: without the controls and readouts the chosen panels use the whole width', async () => {
  for (const [q, id] of [['?preset=A&panels=stage', 'stage'], ['?preset=A&theme=projector&panels=stage,plots', 'stage'], ['?preset=A&panels=map', 'map']]) {
    const page = await open(q, { viewport: { width: 1280, height: 900 } });
    await fpReady(page);
    const w = await page.evaluate((id) => document.getElementById(id).getBoundingClientRect().width / innerWidth, id);
    assert(w >= 0.9, `${q}: #${id} is ${(100 * w).toFixed(0)} % of the width`);
    await page._close();
  }
});

test('embed: the lecture example drives A and C through the API', async () => {
  const page = await open('examples/lecture.html', { viewport: { width: 1400, height: 900 } });
  await page.waitForFunction(() => /^0\.\d{4}$/.test(document.getElementById('a-lambda').textContent) && /^0\.\d{4}$/.test(document.getElementById('c-lambda').textContent), null, { timeout: 30000 });
  const lam = await page.evaluate(() => [document.getElementById('a-lambda').textContent, document.getElementById('c-lambda').textContent]);
  assert(lam[0] === cliStable(69, 14000, 816).max_abs_eigenvalue.toFixed(4) && lam[1] === cliStable(76.5, 20000, 816).max_abs_eigenvalue.toFixed(4), `|λ|max ${lam}`);
  await page.click('#play');
  await page.waitForFunction(() => /^walking/.test(document.getElementById('a-gait').textContent) && /^walking/.test(document.getElementById('c-gait').textContent), null, { timeout: 20000 });
  await page.click('#push');
  await page.waitForFunction(() => /^took off/.test(document.getElementById('a-gait').textContent), null, { timeout: 20000 });
  assert(/^walking/.test(await page.textContent('#c-gait')), 'C walks on');
  await page._close();
});
