// End-to-end tests of bslip without a server: the built folder opened from
// disk runs its workers as when served, and dist/bslip.html, the page in one
// file, works alone in an empty folder without any request (issue #11).
import {
  assert, mainThreadFree, near, cliStable, open, pageNumber, fpReady, readouts, parseFp, shot, test, report, errors, DIST, ALL, ENGINE, isHidden,
} from './harness.mjs';
import { copyFileSync, mkdtempSync, readdirSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { gzipSync } from 'node:zlib';

/** Where the shown analysis was computed: "worker" or "main-thread" (#fp's data-computed-by). */
const computedBy = (page) => page.evaluate(() => document.getElementById('fp').dataset.computedBy);

/** The readouts of preset A match `bslip fixed-points --json`: y*, Δx*, |λ| and the speed. */
function matchesPresetA(r, where) {
  const ref = cliStable(69, 14000, 816);
  assert(r.stable === 'true' && r.stability === 'stable', `${where}: ${r.fp} ${r.stability}`);
  const fp = parseFp(r.fp);
  near(fp.y, ref.y, 6e-5, `${where}: y*`);
  near(fp.dx, ref.dx, 6e-5, `${where}: Δx*`);
  assert(r.eigen.includes(ref.max_abs_eigenvalue.toFixed(4)), `${where}: |λ| ${r.eigen} vs ${ref.max_abs_eigenvalue}`);
  const speed = pageNumber(/([0-9.,]+) m\/s/.exec(r.note)[1]);
  near(speed, ref.speed, 6e-4, `${where}: steady-state speed`);
}

/**
 * Waits until the map is complete and checks it filled coarse to fine (the
 * coarse layer complete first, the fine one later). Meanwhile records every
 * frame interval in the page (requestAnimationFrame). Returns the map's times
 * and the intervals (ms).
 */
async function mapFills(page, where, timeout = 240000) {
  await page.evaluate(() => {
    window.bslipTestIntervals = [];
    let last;
    const tick = (t) => {
      if (last !== undefined) window.bslipTestIntervals.push(t - last);
      last = t;
      // The coarse layer complete and the fine one not yet, seen at a frame
      // (the map from curves may take under a second between the two, less
      // than the poll below).
      const p = window.bslipPerf;
      if (p && p.mapCoarseMs > 0 && !(p.mapFullMs > 0)) window.bslipTestCoarseSeen = true;
      if (!window.bslipTestStop) requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  });
  const start = Date.now();
  let coarseSeenBeforeFull = false;
  for (;;) {
    const perf = await page.evaluate(() => window.bslipPerf);
    if (perf && perf.mapCoarseMs > 0 && !(perf.mapFullMs > 0)) coarseSeenBeforeFull = true;
    if (perf && perf.mapFullMs > 0) {
      coarseSeenBeforeFull ||= await page.evaluate(() => window.bslipTestCoarseSeen === true);
      assert(coarseSeenBeforeFull && perf.mapCoarseMs < perf.mapFullMs, `${where}: the map fills coarse to fine (${perf.mapCoarseMs} then ${perf.mapFullMs} ms)`);
      const intervals = await page.evaluate(() => { window.bslipTestStop = true; return window.bslipTestIntervals; });
      return { coarseMs: perf.mapCoarseMs, fullMs: perf.mapFullMs, workMedianMs: perf.workMedianMs, ownMedianMs: perf.ownMedianMs, perf, intervals };
    }
    assert(Date.now() - start < timeout, `${where}: the map did not fill within ${timeout / 1000} s: ${JSON.stringify(perf)}`);
    await page.waitForTimeout(1000);
  }
}

/** The q-quantile of `v`. */
const quantile = (v, q) => [...v].sort((a, b) => a - b)[Math.min(v.length - 1, Math.floor(q * v.length))];

test('dist/index.html from disk: fixed points and map from workers, coarse to fine, the main thread free', async () => {
  const page = await open('', { file: true });
  const r = await fpReady(page);
  matchesPresetA(r, 'from disk');
  assert(await computedBy(page) === 'worker', `from disk the analysis comes from the worker, not the main thread: ${await computedBy(page)}`);
  // The fixed-point worker, the branches panel's (shown by default) and the
  // pool (hardwareConcurrency − 1, 2 to 8), all from blob: URLs.
  await page.waitForFunction(() => document.getElementById('branches')?.dataset.state === 'ready', null, { timeout: 60000 });
  const pool = await page.evaluate(() => Math.min(8, Math.max(2, (navigator.hardwareConcurrency || 2) - 1)));
  const workers = page.workers().map((w) => w.url());
  assert(workers.length === 2 + pool && workers.every((u) => u.startsWith('blob:')), `a fixed-point, a branches and ${pool} map workers from blob: URLs: ${workers}`);
  const map = await mapFills(page, 'from disk');
  const iv = map.intervals;
  report.fromDiskMap = {
    coarseMs: map.coarseMs, fullMs: map.fullMs, frames: iv.length, workMedianMs: map.workMedianMs, ownMedianMs: map.ownMedianMs,
    intervalMedianMs: quantile(iv, 0.5), intervalP95Ms: quantile(iv, 0.95), intervalMaxMs: Math.max(...iv),
  };
  report.fromDiskMap.perFrameMs = Object.fromEntries(Object.entries(map.perf).filter(([k]) => k.endsWith('PerFrameMs') || k === 'workMeanMs'));
  report.fromDiskMap.barMet = report.fromDiskMap.intervalMedianMs <= 17;
  // The frame loop ran on while the pool scanned, and the page's own work
  // per frame stayed a small part of each frame. The 17 ms a frame
  // is the bar, reported above: on a 2-core machine whose cores both scan,
  // the interval measures the machine's load as well (CI saw 33 ms).
  assert(iv.length > 60, `frames while the map filled: ${JSON.stringify(report.fromDiskMap)}`);
  mainThreadFree(map.ownMedianMs, quantile(iv, 0.5), 'while the map filled from disk');
  const after = await readouts(page);
  assert(after.noticeHidden && after.notices.length === 0, `no notice from disk: ${JSON.stringify(after.notices)}`);
  await shot(page, 'from-disk-workers');
  await page._close();
});

test('a worker that never starts is detected, from disk and served: main thread and a notice that says why', async () => {
  // The page posts each worker its compiled module first; dropping it leaves
  // the real worker script waiting, so only its start timeout can notice.
  const drop = () => {
    const post = Worker.prototype.postMessage;
    Worker.prototype.postMessage = function (m, ...rest) {
      if (m instanceof WebAssembly.Module) return undefined;
      return post.call(this, m, ...rest);
    };
  };
  const late = /did not start within 15 s/;
  // From disk (the offline bundle's classic worker) and served (src/web/workers/spawn.rs's
  // module worker), side by side with a healthy served page.
  const disk = await open('', { file: true, init: drop, allowErrors: late });
  const served = await open('', { init: drop, allowErrors: late });
  const healthy = await open('');
  for (const [page, where, prefix] of [[disk, 'from disk', 'opened from disk, the'], [served, 'served', 'the']]) {
    await page.waitForFunction(() => /the map cannot be computed/.test(document.getElementById('notice-list').textContent), null, { timeout: 40000 });
    const r = await fpReady(page);
    matchesPresetA(r, `${where}, main-thread fallback`);
    assert(await computedBy(page) === 'main-thread', `${where}: after the failure the main thread computes: ${await computedBy(page)}`);
    const want = new RegExp(`^${prefix} fixed-point worker failed \\(.*did not start within 15 s\\): fixed points are computed on the main thread`);
    assert(r.notices.some((n) => want.test(n)), `${where}: the notice names the failure: ${JSON.stringify(r.notices)}`);
    await page._close();
  }
  // A worker that started is not failed by the timeout later.
  const r = await readouts(healthy);
  assert(r.noticeHidden && await computedBy(healthy) === 'worker', `healthy page after 15 s: ${r.notice}`);
  await healthy._close();
});

test('dist/bslip.html alone in an empty folder: preset A as the CLI, the map, URL parameters, no requests', async () => {
  const src = join(DIST, 'bslip.html');
  const bytes = readFileSync(src);
  report.singleFile = { rawKB: +(bytes.length / 1024).toFixed(1), gzipKB: +(gzipSync(bytes, { level: 9 }).length / 1024).toFixed(1) };
  const dir = mkdtempSync(join(tmpdir(), 'bslip-single-'));
  try {
    const file = join(dir, 'bslip.html');
    copyFileSync(src, file);
    assert(readdirSync(dir).length === 1, 'the folder holds the one file');
    const self = pathToFileURL(file).href;
    const errorsBefore = errors.length;
    const page = await open('?preset=A', { file });
    const r = await fpReady(page);
    matchesPresetA(r, 'bslip.html');
    assert(await computedBy(page) === 'worker', `bslip.html: the analysis comes from a worker: ${await computedBy(page)}`);
    assert(r.noticeHidden, `bslip.html: no notice: ${r.notice}`);
    await mapFills(page, 'bslip.html');
    // A share link names the single file.
    await page.click('#share');
    const link = await page.inputValue('#share-text');
    assert(link.startsWith(`${self}?`) && link.includes('alpha=69'), `share link ${link}`);
    await shot(page, 'single-file');
    const requests = page._requests;
    await page._close();
    // URL parameters work as on the served page.
    const q = '?preset=running&theme=projector&autoplay=0&embed=1';
    const run = await open(q, { file });
    const rr = await fpReady(run);
    const ref = cliStable(68, 20000, 1785, 'running');
    near(parseFp(rr.fp).y, ref.y, 6e-5, `bslip.html${q}: running y*`);
    assert(+rr.alpha === 68 && +rr.energy === 1785 && !rr.playing, `bslip.html${q}: ${rr.alpha} ${rr.energy} playing=${rr.playing}`);
    assert(await run.evaluate(() => getComputedStyle(document.body).backgroundColor) === 'rgb(0, 0, 0)', 'theme=projector');
    assert(await isHidden(run, 'header.bar'), 'embed=1 hides the header');
    const runRequests = run._requests;
    await run._close();
    // The requests, where the engine tells them (WebKit's driver does not).
    if (requests && runRequests) {
      requests.push(...runRequests);
      const outside = requests.filter((u) => !(u.startsWith(self) || u.startsWith('blob:') || u.startsWith('data:')));
      assert(outside.length === 0, `requests beyond the file, blob: and data:: ${outside}`);
      // (Firefox's BiDi does not report the navigation to a file: URL.)
      const own = requests.filter((u) => u.startsWith('file:'));
      assert(own.length === (ENGINE === 'chromium' ? 2 : 0), `the file itself, once per open: ${own}`);
    }
    const mine = errors.slice(errorsBefore);
    assert(mine.length === 0, `console errors: ${mine}`);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}, { engines: ALL });

test('release build: the wasm imports have short names, and the renaming refuses a glue it does not know', async () => {
  const { minifyImports, shortName } = await import('../../scripts/minify-imports.mjs');
  const wasmFile = readdirSync(DIST).find((f) => f.endsWith('_bg.wasm'));
  const imports = WebAssembly.Module.imports(new WebAssembly.Module(readFileSync(join(DIST, wasmFile))));
  assert(imports.length > 100, `${imports.length} imports`);
  assert(imports.every((im, i) => im.module === 'w' && im.name === shortName(i) && im.kind === 'function'),
    `imports not renamed: ${JSON.stringify(imports.slice(0, 3))}`);
  assert(['_a', '_Z', '_aa', '_ab', '_ba', '_ZZ', '_aaa'].join() === [0, 51, 52, 53, 104, 2755, 2756].map(shortName).join(), 'short names');
  // A module with one imported function `f` of module `m` (type () -> ()).
  const bytes = (...b) => Buffer.from(b);
  const tiny = Buffer.concat([
    bytes(0, 0x61, 0x73, 0x6d, 1, 0, 0, 0),
    bytes(1, 4, 1, 0x60, 0, 0),
    bytes(2, 7, 1, 1, 0x6d, 1, 0x66, 0, 0),
  ]);
  const ok = minifyImports(tiny, 'const i={f:function(){}};return{"m":i}');
  assert(ok.glue === 'const i={_a:function(){}};return{"w":i}', ok.glue);
  assert(WebAssembly.Module.imports(new WebAssembly.Module(ok.wasm))[0].name === '_a', 'renamed in the wasm');
  const refuses = (glue, what) => {
    let threw = false;
    try { minifyImports(tiny, glue); } catch { threw = true; }
    assert(threw, `accepted ${what}`);
  };
  refuses('const i={f:function(){}, g:f};return{"m":i}', 'a name twice');
  refuses('const i={g:function(){}};return{"m":i}', 'a missing name');
  refuses('const i={f:function(){}};return{"n":i}', 'another module key');
});
