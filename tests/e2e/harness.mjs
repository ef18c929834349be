// The harness of the end-to-end tests (tests/e2e/run.mjs): the browser, the
// loopback server, opening the page, reading its readouts, and the real
// `bslip` CLI to compare with. Test files (`*.test.mjs`) import from here.
//
// One engine per run (`--engine chromium|firefox|webkit`, engines.mjs):
// Chromium runs every test; a test registered with `{ engines: ALL }` (the
// cross-engine share) runs in Firefox and WebKit too. Its page is one of
// engines.mjs's adapters there, with the same methods as Playwright's Page.
import { chromium } from 'playwright-core';
import { execFileSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, readdirSync, readFileSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { gzipSync } from 'node:zlib';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { injectHtml, serve } from './serve.mjs';
import { ENGINES, consoleHook, downloadHook, launchFirefox, launchWebKit, scriptOf, within } from './engines.mjs';

export const here = dirname(fileURLToPath(import.meta.url));
export const ROOT = resolve(here, '../..');
export const DIST = process.env.BSLIP_DIST || join(ROOT, 'dist');
export const CLI = process.env.BSLIP_CLI || join(ROOT, 'target/release/bslip');
export const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';

/** The engine of this run: `--engine NAME` or BSLIP_ENGINE, else chromium. */
export const ENGINE = (() => {
  const i = process.argv.indexOf('--engine');
  const name = i >= 0 ? process.argv[i + 1] : process.env.BSLIP_ENGINE || 'chromium';
  if (!ENGINES.includes(name)) throw new Error(`unknown engine ${name}: expected one of ${ENGINES.join(', ')}`);
  return name;
})();
/** Every engine: the option of a test in the cross-engine share. */
export const ALL = ENGINES;
// Chromium's artifacts where they were; the other engines' beside them.
export const ART = process.env.BSLIP_ARTIFACTS || join(ROOT, 'artifacts/e2e', ENGINE === 'chromium' ? '' : ENGINE);
mkdirSync(ART, { recursive: true });

export const tests = [];
/** Registers a test; `engines` (default Chromium only) lists where it runs. */
export const test = (name, fn, { engines = ['chromium'] } = {}) => tests.push({ name, fn, engines });
export const report = {};

export function assert(cond, msg) {
  if (!cond) throw new Error(msg);
}
/**
 * The main thread stayed free while workers computed: the page's own work
 * per frame (`bslipPerf.ownMedianMs`, its frame callback from first line to
 * last) is at most half the median interval between frames, both over the
 * same frames. A bar in milliseconds (the issues' 17 ms a frame) is
 * reported, not asserted: on a shared machine the interval measures the
 * machine's load as well as the page.
 */
export function mainThreadFree(ownMedianMs, intervalMedianMs, where) {
  assert(ownMedianMs > 0 && intervalMedianMs > 0 && ownMedianMs <= 0.5 * intervalMedianMs,
    `${where}: the page's own work per frame (median ${ownMedianMs} ms) is over half the frame interval (median ${intervalMedianMs} ms)`);
}

export function near(a, b, tol, what) {
  assert(Math.abs(a - b) <= tol, `${what}: ${a} vs ${b} (tolerance ${tol})`);
}

export function cli(args) {
  return JSON.parse(execFileSync(CLI, args, { encoding: 'utf8' }));
}
export function cliStable(alpha, k, energy, gait = 'walking') {
  const out = cli(['fixed-points', '--alpha', `${alpha}`, '--k', `${k}`, '--energy', `${energy}`, '--gait', gait, '--json']);
  // The CLI's own choice: "best" is the index of the most stable stable
  // fixed point (report::best), or null when none is stable.
  return out.best === null ? undefined : out.fixed_points[out.best];
}

/** `bslip step` from a walking apex (dx, y): {ok, next: {dx, y}} or {ok: false, failure}. */
export function cliStep(alpha, k, energy, { dx = 0, y, gait = 'walking' }) {
  const args = ['step', '--alpha', `${alpha}`, '--k', `${k}`, '--energy', `${energy}`, '--y', `${y}`, '--gait', gait, '--json'];
  if (gait === 'walking') args.push('--dx', `${dx}`);
  const out = cli(args);
  return out.ok ? { ok: true, next: out.step.next_apex, step: out.step } : { ok: false, failure: out.step.failure };
}

/** Iterates the walking step map from (dx, y): the good steps before the first failure, and the failure. */
export function cliSteps(alpha, k, energy, dx, y, max = 40) {
  for (let n = 0; n < max; n++) {
    const s = cliStep(alpha, k, energy, { dx, y });
    if (!s.ok) return { steps: n, failure: s.failure };
    ({ dx, y } = s.next);
  }
  return { steps: max, failure: null };
}

export let browser, server;
export const errors = [];
export const openPages = [];

// WebKit: the console hook and each page's init scripts go into the HTML
// (engines.mjs). Served pages get them from the server (`/__init/<id>/`
// URLs carry a page's init scripts); pages from disk, from a copy.
const inits = new Map();
const hookScript = scriptOf(downloadHook) + scriptOf(consoleHook);
// (A `</script` in a script's text would end its element: written `<\/script`.)
const initScript = (list) => list.map(([fn, arg]) => scriptOf(fn, arg).replace(/<\/script/gi, '<\\/script')).join('\n');
export const inject = ENGINE === 'webkit' ? { hook: hookScript, init: (id) => initScript(inits.get(+id) ?? []) } : undefined;

/** `init` of open() as a list of [function, argument]. */
const initList = (init) => (!init ? [] : typeof init === 'function' ? [[init]] : [[init[0], init[1]]]);

/** Serves `dir` on a new loopback origin as the harness's own server does (WebKit: with the hook). */
export const serveDir = (dir, base = '/') => serve(dir, base, { inject });

/**
 * The HTML file `path` with the hook and `scripts` as its first script:
 * a file of dist/ in a copy of dist/ (its other files linked), any other
 * file (a test's own copy) in place.
 */
function injectedFile(path, scripts) {
  const html = (p) => injectHtml(readFileSync(p, 'utf8'), hookScript + scripts);
  if (dirname(path) !== DIST) {
    writeFileSync(path, html(path));
    return path;
  }
  const dir = mkdtempSync(join(tmpdir(), 'bslip-webkit-dist-'));
  for (const f of readdirSync(DIST)) {
    if (f.endsWith('.html')) writeFileSync(join(dir, f), html(join(DIST, f)));
    else symlinkSync(join(DIST, f), join(dir, f));
  }
  return join(dir, path.slice(DIST.length + 1));
}

/** Waits until the page has drawn two more frames. */
export async function frames(page, n = 2) {
  for (let i = 0; i < n; i++) await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r())));
}

/**
 * Opens the page with `query`. Options: `base` (serve under a sub-path),
 * `file` (open from disk: `true` for dist/index.html, or the absolute path
 * of an HTML file), `viewport`, `init` (a function run in the
 * page before its scripts, e.g. a test hook), `allowErrors` (a RegExp of
 * console errors this page is expected to log, e.g. an injected worker fault).
 */
export async function open(query = '', { base, file, viewport, init, allowErrors } = {}) {
  if (ENGINE !== 'chromium') return openOther(query, { base, file, viewport, init, allowErrors });
  const path = file === true ? join(DIST, 'index.html') : file;
  const srv = file ? { url: pathToFileURL(path).href, close: async () => {} } : base ? await serve(DIST, base) : server;
  const context = await browser.newContext({ viewport: viewport ?? { width: 1400, height: 1000 }, acceptDownloads: true });
  if (init) await context.addInitScript(...(Array.isArray(init) ? init : [init]));
  const page = await context.newPage();
  const origin = file ? 'file://' : new URL(srv.url).origin;
  const expected = (text) => allowErrors && allowErrors.test(text);
  page.on('console', (m) => {
    if (m.type() === 'error' && !expected(m.text())) errors.push(`${page.url()}: console error: ${m.text()}`);
  });
  page.on('pageerror', (e) => {
    if (!expected(e.message)) errors.push(`${page.url()}: page error: ${e.message}`);
  });
  page.on('dialog', async (d) => {
    errors.push(`${page.url()}: unexpected dialog: ${d.message()}`);
    await d.dismiss();
  });
  page._requests = []; // every URL this page requested
  page.on('request', (r) => {
    const u = r.url();
    page._requests.push(u);
    if (!(u.startsWith(origin) || u.startsWith('blob:') || u.startsWith('data:'))) {
      errors.push(`network request outside loopback: ${u}`);
    }
  });
  await page.goto(srv.url + query);
  page._close = async () => {
    const i = openPages.indexOf(page);
    if (i >= 0) openPages.splice(i, 1);
    await context.close();
    if (base) await srv.close();
  };
  openPages.push(page);
  return page;
}

let nextInit = 1;

/**
 * open() in Firefox and WebKit (engines.mjs's pages); also for a page of
 * another server (`url`: its address, `close`: what closes it with the page).
 */
export async function openOther(query, { base, file, viewport, init, allowErrors, url, close } = {}) {
  const list = initList(init);
  const expected = (text) => allowErrors && allowErrors.test(text);
  let target;
  let srv = null;
  if (url) {
    target = url;
  } else if (file) {
    let path = file === true ? join(DIST, 'index.html') : file;
    if (ENGINE === 'webkit') path = injectedFile(path, initScript(list));
    target = pathToFileURL(path).href + query;
  } else {
    srv = base ? await serve(DIST, base, { inject }) : server;
    target = srv.url + query;
  }
  if (ENGINE === 'webkit' && list.length && !file) {
    // The page's init scripts, by a prefix of its URL (serve.mjs).
    const id = nextInit++;
    inits.set(id, list);
    const u = new URL(target);
    u.pathname = `/__init/${id}${u.pathname}`;
    target = u.href;
  }
  const origin = file ? 'file://' : new URL(target).origin;
  const requests = ENGINE === 'firefox' ? [] : null;
  const page = await browser.newPage({
    viewport: viewport ?? { width: 1400, height: 1000 },
    init: list,
    onConsoleError: (text) => { if (!expected(text)) errors.push(`${page.url()}: ${text}`); },
    onRequest: (u) => {
      requests.push(u);
      if (!url && !(u.startsWith(origin) || u.startsWith('blob:') || u.startsWith('data:'))) errors.push(`network request outside loopback: ${u}`);
    },
  });
  // Every URL the page requested, where the engine tells (not WebKit's driver).
  page._requests = requests;
  await page.goto(target);
  page._close = async () => {
    const i = openPages.indexOf(page);
    if (i >= 0) openPages.splice(i, 1);
    for (const e of await page.pageErrors()) if (!expected(e)) errors.push(`${page.url()}: ${e}`);
    await page.close();
    if (base && srv) await srv.close();
    if (close) await close();
  };
  openPages.push(page);
  return page;
}

/** The page inside the iframe `sel` of `page` (Playwright's Frame in Chromium). */
export async function frameOf(page, sel) {
  if (ENGINE === 'chromium') return (await page.$(sel)).contentFrame();
  return page.frame(sel);
}

/**
 * Clicks `sel`, which downloads a file; resolves to {name, text}. Chromium
 * saves the download; the other engines keep its blob (engines.mjs's hook).
 */
export async function download(page, sel) {
  if (ENGINE === 'chromium') {
    const [d] = await Promise.all([page.waitForEvent('download'), page.click(sel)]);
    return { name: d.suggestedFilename(), text: readFileSync(await d.path(), 'utf8') };
  }
  const n = await page.evaluate(() => window.__bslipDownloads.length);
  await page.click(sel);
  await page.waitForFunction((n) => window.__bslipDownloads.length > n, n, { timeout: 10000 });
  return page.evaluate(async (n) => {
    const d = window.__bslipDownloads[n];
    return { name: d.name, text: d.blob ? await d.blob.text() : await (await fetch(d.href)).text() };
  }, n);
}

export async function fpReady(page) {
  await page.waitForFunction(() => {
    const s = document.querySelector('#fp')?.dataset.stable;
    return s && s !== 'pending' && s !== 'unknown';
  }, null, { timeout: 20000 });
  return await readouts(page);
}

export async function readouts(page) {
  await frames(page);
  return await page.evaluate(() => {
    const t = (id) => document.getElementById(id)?.textContent ?? '';
    const fp = document.getElementById('fp');
    return {
      status: t('gait-status'),
      statusKey: document.getElementById('gait-status').dataset.status,
      phase: t('phase'),
      speed: t('speed-out'),
      fp: t('fp'),
      stable: fp.dataset.stable,
      eigen: t('eigen'),
      stability: t('stability'),
      note: t('fp-note'),
      notices: [...document.querySelectorAll('#notice-list > li')].map((li) => li.textContent),
      notice: [...document.querySelectorAll('#notice-list > li')].map((li) => li.textContent).join('\n'),
      noticeHidden: document.getElementById('notice').hidden,
      kHat: t('k-hat'),
      eHat: t('energy-hat'),
      time: parseFloat(document.getElementById('stage').dataset.time ?? 'NaN'),
      stagePhase: document.getElementById('stage').dataset.phase,
      failure: document.getElementById('gait-status').dataset.failure,
      playing: document.getElementById('play').getAttribute('aria-pressed') === 'true',
      alpha: document.getElementById('alpha').value,
      k: document.getElementById('k').value,
      energy: document.getElementById('energy').value,
    };
  });
}

/** A number as the page shows it, in any of its languages (decimal comma, U+2212 minus). */
export const pageNumber = (t) => parseFloat(t.replace('−', '-').replace(',', '.'));

export function parseFp(text) {
  const dx = /Δx\* = ([+−-]?[0-9.,]+)/.exec(text);
  const y = /y\* = ([0-9.,]+)/.exec(text);
  return { dx: dx ? pageNumber(dx[1]) : null, y: y ? pageNumber(y[1]) : null };
}

export async function shot(page, name) {
  await page.screenshot({ path: join(ART, `${name}.png`), fullPage: true });
}

/** The box of `sel` in viewport CSS px (Playwright's boundingBox, in every engine). */
export function box(page, sel) {
  return page.evaluate((s) => {
    const r = document.querySelector(s).getBoundingClientRect();
    return { x: r.x, y: r.y, width: r.width, height: r.height };
  }, sel);
}

/** Scrolls `sel` into the middle of the viewport. */
export function scrollTo(page, sel) {
  return page.evaluate((s) => document.querySelector(s).scrollIntoView({ block: 'center' }), sel);
}

/** Whether the element `sel` is not shown (Playwright's isHidden in every engine). */
export async function isHidden(page, sel) {
  return page.evaluate((s) => {
    const e = document.querySelector(s);
    if (!e) return true;
    const r = e.getBoundingClientRect();
    return r.width === 0 || r.height === 0 || getComputedStyle(e).visibility === 'hidden';
  }, sel);
}

export async function paused(page) {
  if ((await page.getAttribute('#play', 'aria-pressed')) === 'true') await page.click('#play');
}

// ---------------------------------------------------------------------------


/** Each test's deadline (ms). */
const TEST_DEADLINE_MS = 600000;

/** Runs the registered tests whose name contains `filter`; returns the exit code. */
export async function runAll(filter, skip = []) {
if (ENGINE === 'chromium') {
  browser = await chromium.launch({
    executablePath: CHROMIUM,
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
      '--disable-component-update', '--disable-sync', '--disable-dev-shm-usage'],
  });
} else {
  browser = ENGINE === 'firefox' ? await launchFirefox() : await launchWebKit();
}
server = await serve(DIST, '/', { inject });
console.log(`engine: ${ENGINE}`);
let failed = 0;
let ran = 0;
for (const t of tests) {
  if (!t.engines.includes(ENGINE)) continue;
  if (filter && !t.name.includes(filter)) continue;
  if (skip.some((s) => t.name.includes(s))) continue;
  ran++;
  const start = Date.now();
  try {
    // A deadline for each test: a browser or driver that stops answering
    // fails that test, and the run goes on (the longest test takes about a
    // minute on a loaded 2-core host).
    await within(t.fn(), TEST_DEADLINE_MS, 'the test');
    console.log(`ok   ${t.name} (${Date.now() - start} ms)`);
  } catch (e) {
    failed++;
    console.log(`FAIL ${t.name}: ${e.message}`);
    for (const p of [...openPages]) {
      await p.screenshot({ path: join(ART, `failed-${tests.indexOf(t)}.png`), fullPage: true }).catch(() => {});
    }
  }
  for (const p of [...openPages]) await p._close();
}
if (errors.length) {
  failed++;
  console.log(`FAIL no console errors or outside requests on any path:\n  ${[...new Set(errors)].join('\n  ')}`);
} else {
  console.log('ok   no console errors or outside requests on any path');
}
await server.close();
report.engine = { name: ENGINE, version: typeof browser.version === 'function' ? await browser.version() : browser.version };
await browser.close();
console.log('measured:', JSON.stringify(report, null, 1));
writeFileSync(join(ART, 'measurements.json'), JSON.stringify(report, null, 1));
// The plain closing line (the console check counts as one more test).
console.log(`${ran + 1 - failed} passed, ${failed} failed (${ENGINE})`);
return failed || ran === 0 ? 1 : 0;
}

/** A lesson (www/lessons/*.json) with every text in language `lang` as the
 * lesson script picks it for a page of that language (the exact key, the
 * same primary language, English, the first); plain texts as they are. */
export function inLanguage(lesson, lang) {
  const pick = (v) => {
    if (v === null || typeof v !== 'object' || Array.isArray(v)) return v;
    const keys = Object.keys(v), low = lang.toLowerCase(), primary = low.split('-')[0];
    const k = keys.find((t) => t.toLowerCase() === low) || keys.find((t) => t.toLowerCase().split('-')[0] === primary)
      || keys.find((t) => t.toLowerCase() === 'en') || keys[0];
    return v[k];
  };
  return {
    ...lesson,
    title: pick(lesson.title),
    scenes: lesson.scenes.map((s) => Object.fromEntries(Object.entries(s).map(([k, v]) => [k, pick(v)]))),
  };
}
