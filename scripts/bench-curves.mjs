// The 816 J map drawn from curves against the native full scan of the same
// slice, in the same run (issue 19's bar: the page's map complete in at
// most a quarter of the native scan's time): `runs` fresh loads of the
// page in headless Chromium (the default pool, preset A), each timed to
// the map complete (`bslipPerf.mapFullMs`: regions and curves), and
// `bslip scan --gait both` over the map's 81 × 101 cells and
// `bslip boundaries --energy 816` timed natively before and after the
// loads. Medians; the ratio of the medians (docs/performance.md).
// Needs the release builds (trunk build --release --public-url ./;
// cargo build --release --bin bslip), or $BSLIP_DIST and $BSLIP_CLI.
//   node scripts/bench-curves.mjs [runs=3]
import { chromium } from '../tests/e2e/node_modules/playwright-core/index.mjs';
import { serve } from '../tests/e2e/serve.mjs';
import { execFileSync } from 'node:child_process';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const runs = +(process.argv[2] || 3);
const cli = process.env.BSLIP_CLI || join(root, 'target/release/bslip');
const median = (v) => [...v].sort((a, b) => a - b)[Math.floor(v.length / 2)];

/** Wall time (ms) of the CLI run with `args`. */
function timed(args) {
  const t0 = performance.now();
  execFileSync(cli, args, { encoding: 'utf8', maxBuffer: 1 << 26 });
  return performance.now() - t0;
}
const nativeScan = () => timed(['scan', '--energy', '816', '--alpha', '60:80:0.25', '--k', '5000:30000:250', '--gait', 'both', '--csv']);
const nativeBoundaries = () => timed(['boundaries', '--energy', '816', '--json']);

const browser = await chromium.launch({ executablePath: process.env.CHROMIUM || '/usr/bin/chromium', args: ['--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage'] });
const srv = await serve(process.env.BSLIP_DIST || join(root, 'dist'));
const scan = [nativeScan()];
const boundaries = [nativeBoundaries()];
const page = { fullMs: [], fillMs: [], curvesMs: [] };
for (let i = 0; i < runs; i++) {
  const ctx = await browser.newContext({ viewport: { width: 1400, height: 1000 } });
  const p = await ctx.newPage();
  await p.goto(`${srv.url}?preset=A`);
  await p.waitForFunction(() => window.bslipPerf && window.bslipPerf.mapFullMs > 0 && window.bslipMapCurves, null, { timeout: 180000 });
  const perf = await p.evaluate(() => window.bslipPerf);
  page.fullMs.push(+perf.mapFullMs.toFixed(0));
  page.fillMs.push(+(perf.mapFullMs - perf.mapHeldMs).toFixed(0));
  page.curvesMs.push(+perf.mapCurvesMs.toFixed(0));
  await ctx.close();
}
scan.push(nativeScan());
boundaries.push(nativeBoundaries());
const scanMs = median(scan);
console.log(JSON.stringify({
  page,
  nativeFullScanMs: scan.map((t) => +t.toFixed(0)),
  nativeBoundariesMs: boundaries.map((t) => +t.toFixed(0)),
  fullOverNativeScan: +(median(page.fullMs) / scanMs).toFixed(3),
  fillOverNativeScan: +(median(page.fillMs) / scanMs).toFixed(3),
  barsMet: { complete2s: median(page.fullMs) <= 2000, quarterOfNativeScan: median(page.fullMs) <= 0.25 * scanMs },
}));
await browser.close();
await srv.close();
