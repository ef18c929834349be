// The 816 J domain map's fill time with a pool of 1 worker against 2, in
// one headless Chromium, runs alternating, medians (docs/performance.md).
// Needs the release build in dist/ (trunk build --release --public-url ./).
//   node scripts/bench-pool.mjs [runs=3]
import { chromium } from '../tests/e2e/node_modules/playwright-core/index.mjs';
import { serve } from '../tests/e2e/serve.mjs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const runs = +(process.argv[2] || 3);
const browser = await chromium.launch({ executablePath: process.env.CHROMIUM || '/usr/bin/chromium', args: ['--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage'] });
const srv = await serve(join(root, 'dist'));

async function fill(pool) {
  const ctx = await browser.newContext({ viewport: { width: 1400, height: 1000 } });
  await ctx.addInitScript((n) => { window.bslipTestPoolSize = n; }, pool);
  const page = await ctx.newPage();
  await page.goto(`${srv.url}?panels=controls,readouts,map&autoplay=0`);
  await page.waitForFunction(() => Number.isFinite(window.bslipPerf?.mapFullMs), null, { timeout: 180000 });
  const ms = await page.evaluate(() => window.bslipPerf.mapFullMs);
  await ctx.close();
  return ms;
}

const times = { 1: [], 2: [] };
for (let i = 0; i < runs; i++) for (const n of [1, 2]) times[n].push(await fill(n));
const median = (v) => [...v].sort((a, b) => a - b)[Math.floor(v.length / 2)];
const m1 = median(times[1]), m2 = median(times[2]);
console.log(JSON.stringify({ runs: times, median1: m1, median2: m2, speedup: +(m1 / m2).toFixed(3) }));
await browser.close();
await srv.close();
