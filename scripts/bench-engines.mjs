// The 816 J domain map's fill in Chromium, Firefox and WebKit, loads
// alternating between the engines, medians (docs/performance.md): on a
// fresh page (`cold`) and, in the same page, the refill at 816 J after Es
// was moved to 820 J and back (`warm`: the workers' code compiled and
// tiered up by the fills before). With the fill, the workers' own compute
// (`bslipPerf.mapBusyMs`, summed over the workers), so that a gap between
// engines can be told apart: the engines' compiled code, or their start.
// The page shows only the controls, the readouts and the map, paused: the
// map's work alone. Each engine's ratio is against Chromium's median.
// Needs the release build in dist/ (or $BSLIP_DIST) and a display for
// WebKit:
//   xvfb-run -a -s "-screen 0 1920x1280x24" node scripts/bench-engines.mjs [runs=5] [engines=chromium,webkit]
import { chromium } from '../tests/e2e/node_modules/playwright-core/index.mjs';
import { launchFirefox, launchWebKit } from '../tests/e2e/engines.mjs';
import { serve } from '../tests/e2e/serve.mjs';
import { coldAndWarm } from './map-fill.mjs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const runs = +(process.argv[2] || 5);
const engines = (process.argv[3] || 'chromium,webkit').split(',');
const srv = await serve(process.env.BSLIP_DIST || join(root, 'dist'));
const url = `${srv.url}?panels=controls,readouts,map&autoplay=0`;

const launch = {
  chromium: async () => {
    const b = await chromium.launch({ executablePath: process.env.CHROMIUM || '/usr/bin/chromium', args: ['--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage'] });
    return {
      newPage: async (viewport) => {
        const ctx = await b.newContext({ viewport });
        const page = await ctx.newPage();
        page.close = () => ctx.close();
        return page;
      },
      close: () => b.close(),
    };
  },
  firefox: async () => {
    const b = await launchFirefox();
    const ignore = () => {};
    return { newPage: (viewport) => b.newPage({ viewport, onConsoleError: ignore, onRequest: ignore }), close: () => b.close() };
  },
  webkit: async () => {
    const b = await launchWebKit();
    return { newPage: (viewport) => b.newPage({ viewport }), close: () => b.close() };
  },
};

/** One page: the first fill, then the warm refill. */
async function fill(browser) {
  const page = await browser.newPage({ width: 1400, height: 1000 });
  await page.goto(url);
  const r = await coldAndWarm(page);
  await page.close();
  return r;
}

const browsers = {};
for (const e of engines) browsers[e] = await launch[e]();
const seen = Object.fromEntries(engines.map((e) => [e, { cold: [], coldBusy: [], warm: [], warmBusy: [] }]));
for (let i = 0; i < runs; i++) {
  for (const e of engines) {
    const r = await fill(browsers[e]);
    seen[e].cold.push(Math.round(r.cold.ms));
    seen[e].coldBusy.push(Math.round(r.cold.busyMs));
    seen[e].warm.push(Math.round(r.warm.ms));
    seen[e].warmBusy.push(Math.round(r.warm.busyMs));
  }
}
for (const e of engines) await browsers[e].close();
await srv.close?.();

const median = (v) => [...v].sort((a, b) => a - b)[Math.floor(v.length / 2)];
const medians = Object.fromEntries(engines.map((e) => [e, Object.fromEntries(Object.entries(seen[e]).map(([k, v]) => [k, median(v)]))]));
const base = medians[engines[0]];
const ratios = Object.fromEntries(engines.slice(1).map((e) => [
  `${e}Over${engines[0][0].toUpperCase()}${engines[0].slice(1)}`,
  Object.fromEntries(Object.keys(base).map((k) => [k, +(medians[e][k] / base[k]).toFixed(2)])),
]));
console.log(JSON.stringify({ runs: seen, medians, ratios }, null, 1));
process.exit(0);
