// Speed bars of issue #9 measured in the page: the α0 × k map at 816 J to
// full resolution (median of 3 fresh loads, 2 workers), the frame interval
// while it fills, and one walking step at A in the page's wasm
// (window.bslipBench) against natively (`cargo bench --bench model --
// walking_step_A`, same machine). Timings depend on the machine and its
// load: they are reported in artifacts/e2e/measurements.json, and only
// sanity-checked here.
import { assert, open, fpReady, paused, test, report, ALL } from './harness.mjs';

test('speed: the map at 816 J to full resolution, frames while it fills, a walking step in wasm', async () => {
  const runs = [];
  for (let i = 0; i < 3; i++) {
    const page = await open(process.env.MAPQ || '?preset=A');
    await page.waitForFunction(() => window.bslipPerf && window.bslipPerf.mapFullMs > 0, null, { timeout: 180000 });
    const p = await page.evaluate(() => window.bslipPerf);
    runs.push({
      coarseMs: p.mapCoarseMs, fullMs: p.mapFullMs, heldMs: p.mapHeldMs, fillMs: p.mapFullMs - p.mapHeldMs,
      basinFullMs: p.basinFullMs, busyMs: p.mapBusyMs, readyMs: p.mapReadyMs, cells: p.mapCells,
      intervalMedianMs: p.intervalMedianMs, workMedianMs: p.workMedianMs,
    });
    if (i === 2) {
      // One walking step at A, and the walking search at A, in the page's
      // wasm, on the main thread, with the map's workers idle.
      const bench = await page.evaluate(() => window.bslipBench(31));
      assert(bench && bench.stepUs > 0 && bench.searchMs > 0 && bench.branchMs > 0, `bslipBench: ${JSON.stringify(bench)}`);
      report.wasmBench = bench;
    }
    await page._close();
  }
  const median = (key) => runs.map((r) => r[key]).sort((a, b) => a - b)[1];
  // Boundary refinement: more than the 11 × 11 coarse cells, far fewer than
  // the 81 × 101 fine grid.
  assert(runs.every((r) => r.cells > 121 && r.cells < 81 * 101 / 3), `cells ${JSON.stringify(runs)}`);
  // At load the return map's basin goes first (its lines hold the map's
  // back): fullMs counts from the map's start, that wait included; fillMs
  // is the map's own fill, as when the issue measured "today 11.7 s"
  // (there was no basin then).
  // The hold ends with the basin: it never outlasts the basin's own time
  // by more than a few frames. (It is shorter by the time between the
  // basin's start and the map's, which grows on a slow host: a bound on
  // |held − basin| of 250 ms failed once at 252 ms.)
  assert(runs.every((r) => r.heldMs > 0 && r.heldMs < r.fullMs && r.heldMs <= r.basinFullMs + 100), `held ${JSON.stringify(runs)}`);
  report.mapSpeed = {
    runs, fullMsMedian: median('fullMs'), fillMsMedian: median('fillMs'), heldMsMedian: median('heldMs'),
    coarseMsMedian: median('coarseMs'), intervalMedianMs: median('intervalMedianMs'),
  };
  report.barsMet = { ...(report.barsMet || {}), mapFull816J: median('fullMs') <= 2000, mapFill816J: median('fillMs') <= 2000, mapFrameInterval: median('intervalMedianMs') <= 17 };
}, { engines: ALL });

// The page's main thread at rest (the map done), playing and paused: the
// share of a core its tasks take (CDP Performance metrics, TaskDuration over
// 3 s), reported; a paused page draws nothing it shows already, so it must
// take less than half of what a playing one takes.
test('main thread: the share of a core the page takes, playing and paused', async () => {
  const page = await open('?preset=A');
  await page.waitForFunction(() => window.bslipPerf && window.bslipPerf.mapFullMs > 0 && window.bslipPerf.basinCheckedMs > 0, null, { timeout: 180000 });
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Performance.enable');
  const busy = async () => {
    const metric = async () => (await cdp.send('Performance.getMetrics')).metrics.find((m) => m.name === 'TaskDuration').value;
    const [t0, m0] = [Date.now(), await metric()];
    await page.waitForTimeout(3000);
    return (await metric() - m0) / ((Date.now() - t0) / 1000);
  };
  const playing = await busy();
  await paused(page);
  await page.waitForTimeout(1500); // the camera settles
  const pausedShare = await busy();
  report.mainThread = { playingCoreShare: playing, pausedCoreShare: pausedShare };
  assert(playing > 0 && pausedShare < 0.5 * playing, `main thread: playing ${playing}, paused ${pausedShare}`);
  await page._close();
});
