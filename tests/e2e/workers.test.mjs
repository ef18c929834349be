// Workers that cannot hang the page (issue 18): a worker that closes itself,
// one that never answers and one that answers late are found out by their
// deadlines, terminated and replaced; the page says so and shows the new
// parameters' own numbers; numbers of older parameters are never shown as
// current; the pool has one worker per core but one (2 to 8).
import { assert, cliStable, fpReady, frames, near, open, parseFp, readouts, report, test } from './harness.mjs';

// A worker that runs the real module but, after `keep` requests, does
// `act` with every further one: 'close' (self.close()), 'swallow' (never
// answers) or 'late' (answers after `delay` ms). `__BSLIP_GLUE__` is the
// page's glue URL (web::workers::spawn).
function faulty(act, keep = 0, delay = 0) {
  return `import init from __BSLIP_GLUE__;
self.onmessage = (e) => {
  self.onmessage = null;
  init({ module_or_path: e.data }).then(() => {
    const real = self.onmessage;
    let n = 0;
    self.onmessage = (m) => {
      if (++n <= ${keep}) return real(m);
      if (${JSON.stringify(act)} === 'close') self.close();
      else if (${JSON.stringify(act)} === 'late') setTimeout(() => real(m), ${delay});
    };
  });
};`;
}

// Deadlines at half their length (the fixed-point search 3 s, silence 2 s).
const SCALE = 0.5;

function hooks([scale, scripts]) {
  window.bslipTestDeadlineScale = scale;
  window.bslipTestWorkerScript = scripts;
}

async function waitNotice(page, re, timeout = 30000) {
  await page.waitForFunction((src) => new RegExp(src).test(document.getElementById('notice-list').textContent), re.source, { timeout });
}

/** The readouts a frame after the parameters changed: nothing of the old ones. */
async function pendingNow(page) {
  await frames(page, 1);
  const r = await readouts(page);
  assert(r.stable === 'pending', `fixed point marked pending: ${r.stable} (${r.fp})`);
  assert(r.fp === 'searching…', `no old fixed point shown: ${r.fp}`);
  assert(r.eigen === '–' && r.stability === '–', `no old eigenvalues or stability: ${r.eigen} / ${r.stability}`);
  assert(r.note === '', `no old gait note: ${r.note}`);
}

async function showsB(page, by) {
  const ref = cliStable(73, 14000, 816);
  await page.waitForFunction(() => {
    const fp = document.getElementById('fp');
    return fp.dataset.stable !== 'pending' && document.getElementById('alpha').value === '73';
  }, null, { timeout: 30000 });
  const r = await readouts(page);
  const got = parseFp(r.fp);
  near(got.dx, ref.dx, 6e-5, "B's Δx*");
  near(got.y, ref.y, 6e-5, "B's y*");
  assert(r.note.includes(ref.speed.toFixed(3)), `B's own speed ${ref.speed.toFixed(3)} in "${r.note}"`);
  const computedBy = await page.evaluate(() => document.getElementById('fp').dataset.computedBy);
  assert(computedBy === by, `computed by ${computedBy}, expected ${by}`);
  return r;
}

test('workers: one that closes itself is replaced and the page shows B', async () => {
  const t0 = Date.now();
  // Each worker answers one request, then closes itself; its replacement is real.
  const page = await open('', {
    init: [hooks, [SCALE, { 'fixed-points': [faulty('close', 1)], 'map-1': [faulty('close', 1)], 'map-2': [faulty('close', 1)] }]],
  });
  await fpReady(page);
  await page.click('button[data-preset="B"]');
  await pendingNow(page);
  await waitNotice(page, /fixed-point worker failed \(it did not answer within \d+ s\): a new worker takes its place/);
  await showsB(page, 'worker');
  await waitNotice(page, /map worker \d failed \(it stopped answering\): a new worker takes its place/);
  // The basin and the map complete on the replacements.
  await page.waitForFunction(() => document.getElementById('returnmap').dataset.complete === 'true', null, { timeout: 60000 });
  await page.waitForFunction(() => window.bslipPerf && window.bslipPerf.mapFullMs > 0, null, { timeout: 90000 });
  report.workerClosedRecoveryMs = Date.now() - t0;
  await page._close();
});

test('workers: one that never answers, twice: the main thread takes over', async () => {
  const page = await open('?preset=B', { init: [hooks, [SCALE, { 'fixed-points': faulty('swallow') }]] });
  await waitNotice(page, /fixed-point worker failed \(it did not answer within \d+ s\): a new worker takes its place/);
  await waitNotice(page, /fixed-point worker failed again \(it did not answer within \d+ s\): fixed points are computed on the main thread/);
  await showsB(page, 'main-thread');
  await page._close();
});

test('workers: one that answers late is not waited for, and its answer never shows', async () => {
  // The first worker answers A in time, then B only after 20 s: by then it
  // has been replaced, and the replacement's B is what shows.
  const page = await open('', { init: [hooks, [SCALE, { 'fixed-points': [faulty('late', 1, 20000)], 'map-1': [faulty('late', 2, 20000)] }]] });
  await fpReady(page);
  await page.click('button[data-preset="B"]');
  await pendingNow(page);
  await showsB(page, 'worker');
  const r = await readouts(page);
  assert(r.notices.some((n) => /fixed-point worker failed \(it did not answer within 3 s\)/.test(n)), `notice: ${JSON.stringify(r.notices)}`);
  // A map worker that answers late falls silent: replaced, the map completes.
  await waitNotice(page, /map worker 1 failed \(it stopped answering\): a new worker takes its place/, 60000);
  await page.waitForFunction(() => window.bslipPerf && window.bslipPerf.mapFullMs > 0, null, { timeout: 90000 });
  await page._close();
});

// Counts the workers a page starts.
function countWorkers(cores) {
  if (cores !== null) Object.defineProperty(navigator, 'hardwareConcurrency', { get: () => cores });
  const n = { created: 0 };
  window.bslipWorkerCount = n;
  const W = window.Worker;
  window.Worker = class extends W {
    constructor(...a) {
      super(...a);
      n.created++;
    }
  };
}

test('workers: the pool has one worker per core but one, 2 to 8', async () => {
  for (const [cores, pool] of [[1, 2], [2, 2], [4, 3], [8, 7], [64, 8]]) {
    const page = await open('', { init: [countWorkers, cores] });
    await fpReady(page);
    await page.waitForFunction(() => window.bslipPerf && window.bslipPerf.mapCoarseMs > 0, null, { timeout: 60000 });
    const created = await page.evaluate(() => window.bslipWorkerCount.created);
    assert(created === pool + 2, `${cores} cores: ${created} workers, expected the fixed-point and branches workers and ${pool}`);
    await page._close();
  }
});
