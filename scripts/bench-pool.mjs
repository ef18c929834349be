// The 816 J domain map's fill time with a pool of 1 worker against 2, in
// one headless Chromium, runs alternating, medians (docs/performance.md).
// In the same run, the machine's own ceiling for two workers: the same
// map's work natively by one thread and by two at once
// (`cargo run --release --example map_schedule -- --ceiling`), before and
// after the page's runs. Also the fill from the first worker's start
// (`bslipPerf.mapFirstReadyMs` taken off: loading the module takes as long
// with any number of workers) and its speed-up. And the same page's refill
// at 816 J after Es was moved to 820 J and back (`warm`): the engine has
// compiled the module's hot code by then, which on a cold first fill it
// does on the same two cores as the workers.
// Needs the release build in dist/ (trunk build --release --public-url ./),
// or the one in $BSLIP_DIST (e.g. a copy of an earlier build, to compare).
//   node scripts/bench-pool.mjs [runs=5]
import { chromium } from '../tests/e2e/node_modules/playwright-core/index.mjs';
import { serve } from '../tests/e2e/serve.mjs';
import { coldAndWarm } from './map-fill.mjs';
import { execFileSync } from 'node:child_process';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const runs = +(process.argv[2] || 5);
execFileSync('cargo', ['build', '--release', '--quiet', '--example', 'map_schedule'], { cwd: root, stdio: 'inherit' });
const ceiling = () => JSON.parse(execFileSync(join(root, 'target/release/examples/map_schedule'), ['--ceiling'], { encoding: 'utf8' })).ceiling;
const browser = await chromium.launch({ executablePath: process.env.CHROMIUM || '/usr/bin/chromium', args: ['--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage'] });
const srv = await serve(process.env.BSLIP_DIST || join(root, 'dist'));

/** One fill: its time from the start and the workers' own compute time
 * (summed); then, in the same page, the refill after Es is moved to 820 J
 * and back to 816 J (`warm`: the workers' code compiled and tiered up by
 * the fills before, as when a lecturer moves a slider). */
async function fill(pool) {
  const ctx = await browser.newContext({ viewport: { width: 1400, height: 1000 } });
  await ctx.addInitScript((n) => { window.bslipTestPoolSize = n; }, pool);
  const page = await ctx.newPage();
  await page.goto(`${srv.url}?panels=controls,readouts,map&autoplay=0`);
  const { cold: r, warm } = await coldAndWarm(page);
  r.warm = warm;
  await ctx.close();
  return r;
}

const before = ceiling();
const times = { 1: [], 2: [] };
const busy = { 1: [], 2: [] };
// The fill once the first worker has loaded (the module's start, the same
// for any pool size, taken off).
const fromReady = { 1: [], 2: [] };
const warm = { 1: [], 2: [] };
const warmBusy = { 1: [], 2: [] };
for (let i = 0; i < runs; i++) {
  for (const n of [1, 2]) {
    const r = await fill(n);
    warm[n].push(+r.warm.ms.toFixed(0));
    warmBusy[n].push(+r.warm.busyMs.toFixed(0));
    times[n].push(+r.ms.toFixed(0));
    busy[n].push(+r.busyMs.toFixed(0));
    fromReady[n].push(+(r.ms - r.firstReadyMs).toFixed(0));
  }
}
const after = ceiling();
const median = (v) => [...v].sort((a, b) => a - b)[Math.floor(v.length / 2)];
const m1 = median(times[1]), m2 = median(times[2]);
console.log(JSON.stringify({
  runs: times,
  workersComputeMs: busy,
  median1: m1,
  median2: m2,
  speedup: +(m1 / m2).toFixed(3),
  fromFirstReady: fromReady,
  speedupFromFirstReady: +(median(fromReady[1]) / median(fromReady[2])).toFixed(3),
  // The workers' compute summed, 2 against 1: above 1, each worker
  // computes slower while two run (the machine's cores are shared).
  computeGrowth: +(median(busy[2]) / median(busy[1])).toFixed(3),
  // The refill at 816 J in the same page after two fills before it.
  warm: { runs: warm, workersComputeMs: warmBusy, speedup: +(median(warm[1]) / median(warm[2])).toFixed(3), computeGrowth: +(median(warmBusy[2]) / median(warmBusy[1])).toFixed(3) },
  nativeCeiling: { before, after },
}));
await browser.close();
await srv.close();
