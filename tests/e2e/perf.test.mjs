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
      basinFullMs: p.basinFullMs, basinHeldMs: p.basinHeldMs, busyMs: p.mapBusyMs, readyMs: p.mapReadyMs, cells: p.mapCells,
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
  // At load the map's panel is nearer the screen than the return map's
  // (at 1400 × 1000 its top edge shows): the map goes first
  // (bslip::schedule::first) and is never held; the basin waits for it.
  // fullMs counts from the map's start, so it is the map's own fill here.
  assert(runs.every((r) => r.heldMs === 0 && r.basinHeldMs > 0 && r.basinHeldMs <= r.fullMs + 100), `map first: ${JSON.stringify(runs)}`);
  report.mapSpeed = {
    runs, fullMsMedian: median('fullMs'), fillMsMedian: median('fillMs'), heldMsMedian: median('heldMs'), basinHeldMsMedian: median('basinHeldMs'),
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

test('the workers fill the panel nearer the screen first: the map at load, the basin once its panel is in view', async () => {
  const page = await open('?preset=A');
  const done = () => page.waitForFunction(() => window.bslipPerf && window.bslipPerf.mapFullMs > 0 && window.bslipPerf.basinFullMs > 0, null, { timeout: 120000 });
  await done();
  const load = await page.evaluate(() => window.bslipPerf);
  assert(load.mapHeldMs === 0 && load.basinHeldMs > 0, `at load the map goes first: map held ${load.mapHeldMs} ms, basin held ${load.basinHeldMs} ms`);
  // The return map's panel in view, the map's out of it; a new Es
  // restarts both: now the basin goes first and the map waits.
  await page.evaluate(() => {
    document.querySelector('[data-panel="returnmap"]').scrollIntoView({ block: 'start' });
    const e = document.getElementById('energy');
    e.value = '820';
    e.dispatchEvent(new Event('input', { bubbles: true }));
  });
  await page.waitForFunction(() => !(window.bslipPerf.mapFullMs > 0), null, { timeout: 10000 });
  await done();
  const shown = await page.evaluate(() => ({ ...window.bslipPerf, mapTop: document.querySelector('[data-panel="map"]').getBoundingClientRect().bottom }));
  assert(shown.mapTop < 0, `the map's panel is above the screen (bottom ${shown.mapTop})`);
  assert(shown.basinHeldMs === 0 && shown.mapHeldMs > 0, `with the return map in view the basin goes first: basin held ${shown.basinHeldMs} ms, map held ${shown.mapHeldMs} ms`);
  report.nearerFirst = { load: { mapHeldMs: load.mapHeldMs, basinHeldMs: load.basinHeldMs, mapFullMs: load.mapFullMs, basinFullMs: load.basinFullMs },
    returnmapInView: { mapHeldMs: shown.mapHeldMs, basinHeldMs: shown.basinHeldMs, mapFullMs: shown.mapFullMs, basinFullMs: shown.basinFullMs } };
  await page._close();
});
