// The α0 × k map drawn from curves (issue 19): the page's finished curves at
// 816 J against `bslip boundaries --energy 816 --json` (the same kinds, every
// point within 1e-6° and 1e-3 N/m), and hovering a curve names it. The
// map's time against the native full scan (the bar) is a benchmark,
// `node scripts/bench-curves.mjs` (docs/performance.md); this load's time
// is reported in artifacts/e2e/measurements.json (`mapCurves`).
import { assert, open, test, report, cli } from './harness.mjs';

/** The page's curves matched with the CLI's: a list of what differs. */
function compare(page, native) {
  const problems = [];
  if (page.length !== native.length) problems.push(`${page.length} curves in the page, ${native.length} natively`);
  const used = new Set();
  for (const n of native) {
    const i = page.findIndex((p, j) => !used.has(j) && p.kind === n.kind && p.points.length === 2 * n.points.length
      && n.points.every((q, m) => Math.abs(p.points[2 * m] - q.alpha_deg) < 1e-6 && Math.abs(p.points[2 * m + 1] - q.k) < 1e-3));
    if (i < 0) problems.push(`no page curve is the native ${n.kind} curve of ${n.points.length} points from ${JSON.stringify(n.points[0])}`);
    else used.add(i);
  }
  return problems;
}

test('the map from curves: its curves are `bslip boundaries`, a curve is named on hover', async () => {
  const native = cli(['boundaries', '--energy', '816', '--json']);
  assert(native.curves.length >= 3, `native curves: ${native.curves.length}`);
  const page = await open('?preset=A');
  await page.waitForFunction(() => window.bslipPerf && window.bslipPerf.mapFullMs > 0 && window.bslipMapCurves, null, { timeout: 180000 });
  const { perf, curves } = await page.evaluate(() => ({
    perf: window.bslipPerf,
    curves: { energy: window.bslipMapCurves.energy, list: window.bslipMapCurves.curves.map((c) => ({ kind: c.kind, points: [...c.points] })) },
  }));
  assert(curves.energy === 816, `the map's Es: ${curves.energy}`);
  const problems = compare(curves.list, native.curves);
  assert(problems.length === 0, `page vs CLI curves: ${problems.join('; ')}`);
  report.mapCurves = {
    fullMs: perf.mapFullMs, heldMs: perf.mapHeldMs, fillMs: perf.mapFullMs - perf.mapHeldMs, curvesMs: perf.mapCurvesMs,
    coarseMs: perf.mapCoarseMs, cells: perf.mapCells, curves: native.curves.map((c) => c.kind),
  };
  // Hover the middle of the longest curve: the hover line names it.
  const c = curves.list.reduce((a, b) => (b.points.length > a.points.length ? b : a));
  const m = 2 * Math.floor(c.points.length / 4);
  const [a, k] = [c.points[m], c.points[m + 1]];
  await page.evaluate(() => document.getElementById('map').scrollIntoView());
  await page.waitForTimeout(300);
  const at = await page.evaluate(([a, k]) => {
    const f = window.bslipMapFrame;
    const c = document.getElementById('map');
    const s = c.getBoundingClientRect().width / (c.width / window.devicePixelRatio);
    return f && [(f[0] + (a - f[4]) / (f[5] - f[4]) * f[2]) * s, (f[1] + (f[7] - k) / (f[7] - f[6]) * f[3]) * s];
  }, [a, k]);
  assert(at, 'the map publishes its frame');
  const b = await (await page.$('#map')).boundingBox();
  await page.mouse.move(b.x + at[0], b.y + at[1]);
  await page.waitForTimeout(200);
  const text = await page.textContent('#map-info');
  assert(/on a boundary: /.test(text), `hover at ${a}°, ${k} N/m (${c.kind}): ${text}`);
  report.mapCurves.hover = text;
  await page._close();
});
