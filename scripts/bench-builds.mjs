// Two builds of the page against each other in one headless Chromium, loads
// alternating (before against after, docs/performance.md): each load is the
// 816 J map alone (`?panels=controls,readouts,map`) filled to full
// resolution by the pool (`bslipPerf.mapFullMs`), then the page's own wasm
// benchmark (`bslipBench`: a walking step, a fixed-point search, A's branch
// in k). Prints every run and the medians of each build. BENCH_QUERY
// replaces the page's query, e.g. BENCH_QUERY='?preset=A' for the default
// page, where the map shares the workers with the basin (mapMs is then
// from the map's start to its full resolution, as `speed:` reports it).
//   node scripts/bench-builds.mjs RUNS DIR_BEFORE DIR_AFTER
// e.g. `cp -r dist /tmp/dist-before`, change and rebuild, then
//   node scripts/bench-builds.mjs 7 /tmp/dist-before dist
import { chromium } from '../tests/e2e/node_modules/playwright-core/index.mjs';
import { serve } from '../tests/e2e/serve.mjs';

const [runsArg, ...dirs] = process.argv.slice(2);
const runs = +runsArg;
if (!(runs > 0) || dirs.length < 2) {
  console.error('usage: node scripts/bench-builds.mjs RUNS DIR_BEFORE DIR_AFTER');
  process.exit(2);
}
const browser = await chromium.launch({ executablePath: process.env.CHROMIUM || '/usr/bin/chromium', args: ['--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage'] });
const servers = [];
for (const d of dirs) servers.push(await serve(d));
const results = dirs.map(() => ({ mapMs: [], mapHeldMs: [], mapBusyMs: [], mapReplyMaxMs: [], basinFullMs: [], stepUs: [], searchMs: [], branchMs: [] }));
for (let i = 0; i < runs; i++) {
  for (let j = 0; j < dirs.length; j++) {
    const ctx = await browser.newContext({ viewport: { width: 1400, height: 1000 } });
    const page = await ctx.newPage();
    await page.goto(`${servers[j].url}${process.env.BENCH_QUERY || '?panels=controls,readouts,map&autoplay=0'}`);
    await page.waitForFunction(() => Number.isFinite(window.bslipPerf?.mapFullMs), null, { timeout: 180000 });
    const { mapFullMs: mapMs, mapHeldMs, mapBusyMs, mapReplyMaxMs, basinFullMs } = await page.evaluate(() => window.bslipPerf);
    const b = await page.evaluate(() => window.bslipBench(31));
    const r = results[j];
    r.mapMs.push(Math.round(mapMs));
    r.mapHeldMs.push(Math.round(mapHeldMs));
    r.mapBusyMs.push(Math.round(mapBusyMs));
    // The longest the main thread took over one of the map's replies.
    r.mapReplyMaxMs.push(Math.round(mapReplyMaxMs));
    r.basinFullMs.push(Math.round(basinFullMs));
    r.stepUs.push(+b.stepUs.toFixed(2));
    r.searchMs.push(+b.searchMs.toFixed(2));
    r.branchMs.push(+b.branchMs.toFixed(1));
    await ctx.close();
  }
}
const median = (v) => [...v].sort((a, b) => a - b)[Math.floor(v.length / 2)];
for (let j = 0; j < dirs.length; j++) {
  const r = results[j];
  const medians = Object.fromEntries(Object.entries(r).map(([k, v]) => [k, median(v)]));
  console.log(JSON.stringify({ build: dirs[j], runs: r, medians }));
}
await browser.close();
for (const s of servers) s.close?.();
process.exit(0);
