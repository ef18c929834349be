// The α0 × k map drawn from curves (issue 19): the page's finished curves at
// 816 J against `bslip boundaries --energy 816 --json` (the same kinds, each
// page curve's points on the native polyline within 1e-5 (° and kN/m) and
// the native's on the page's, up to where a lost end stops), and hovering a
// curve names it. The
// map's time against the native full scan (the bar) is a benchmark,
// `node scripts/bench-curves.mjs` (docs/performance.md); this load's time
// is reported in artifacts/e2e/measurements.json (`mapCurves`).
import { assert, open, test, report, cli } from './harness.mjs';

/** The distance of `p` from the polyline `poly` (points [α0, k in kN/m]). */
function distance(p, poly) {
  let best = Infinity;
  for (let i = 0; i < poly.length; i++) {
    const a = poly[i], b = poly[Math.min(i + 1, poly.length - 1)];
    const dx = b[0] - a[0], dy = b[1] - a[1], len2 = dx * dx + dy * dy;
    const t = len2 > 0 ? Math.max(0, Math.min(1, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2)) : 0;
    best = Math.min(best, Math.hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy));
  }
  return best;
}

/**
 * Whether every point of `a` lies on the polyline `b` (within ON, in
 * degrees and kN/m), but for points beyond an end of `b` within END of it:
 * where the tracer lost a curve at a singular point (a "lost" end), the
 * page's wasm and the native CLI, whose libm (sin, cos, exp, hypot) differ
 * in the last bits, may take other last steps and stop at other places
 * within that (at 816 J the pitchfork curve's lost end near 72.72°,
 * 17.9 kN/m: the page's points on the native curve within 2.8e-6, its end
 * 6.6e-4 short).
 */
function lies_on(a, b) {
  const ON = 1e-5, END = 2e-3;
  const ends = [b[0], b[b.length - 1]];
  return a.every((p) => distance(p, b) < ON || ends.some((e) => Math.hypot(p[0] - e[0], p[1] - e[1]) < END));
}

/** The page's curves matched with the CLI's: a list of what differs. */
function compare(page, native) {
  const problems = [];
  if (page.length !== native.length) problems.push(`${page.length} curves in the page, ${native.length} natively`);
  const used = new Set();
  const polyOfPage = (p) => Array.from({ length: p.points.length / 2 }, (_, m) => [p.points[2 * m], p.points[2 * m + 1] / 1000]);
  for (const n of native) {
    const np = n.points.map((q) => [q.alpha_deg, q.k / 1000]);
    const i = page.findIndex((p, j) => {
      if (used.has(j) || p.kind !== n.kind) return false;
      const pp = polyOfPage(p);
      return lies_on(pp, np) && lies_on(np, pp);
    });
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
