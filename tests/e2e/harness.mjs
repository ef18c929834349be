// The harness of the end-to-end tests (tests/e2e/run.mjs): the browser, the
// loopback server, opening the page, reading its readouts, and the real
// `bslip` CLI to compare with. Test files (`*.test.mjs`) import from here.
import { chromium } from 'playwright-core';
import { execFileSync } from 'node:child_process';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { serve } from './serve.mjs';

export const here = dirname(fileURLToPath(import.meta.url));
export const ROOT = resolve(here, '../..');
export const DIST = process.env.BSLIP_DIST || join(ROOT, 'dist');
export const CLI = process.env.BSLIP_CLI || join(ROOT, 'target/release/bslip');
export const ART = process.env.BSLIP_ARTIFACTS || join(ROOT, 'artifacts/e2e');
export const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
mkdirSync(ART, { recursive: true });

export const tests = [];
export const test = (name, fn) => tests.push({ name, fn });
export const report = {};

export function assert(cond, msg) {
  if (!cond) throw new Error(msg);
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

export function parseFp(text) {
  const dx = /Δx\* = ([+−-]?[0-9.]+)/.exec(text);
  const y = /y\* = ([0-9.]+)/.exec(text);
  return { dx: dx ? parseFloat(dx[1].replace('−', '-')) : null, y: y ? parseFloat(y[1]) : null };
}

export async function shot(page, name) {
  await page.screenshot({ path: join(ART, `${name}.png`), fullPage: true });
}

export async function paused(page) {
  if ((await page.getAttribute('#play', 'aria-pressed')) === 'true') await page.click('#play');
}

// ---------------------------------------------------------------------------


/** Runs the registered tests whose name contains `filter`; returns the exit code. */
export async function runAll(filter) {
browser = await chromium.launch({
  executablePath: CHROMIUM,
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
    '--disable-component-update', '--disable-sync', '--disable-dev-shm-usage'],
});
server = await serve(DIST);
let failed = 0;
for (const t of tests) {
  if (filter && !t.name.includes(filter)) continue;
  const start = Date.now();
  try {
    await t.fn();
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
await browser.close();
console.log('measured:', JSON.stringify(report, null, 1));
writeFileSync(join(ART, 'measurements.json'), JSON.stringify(report, null, 1));
return failed ? 1 : 0;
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
