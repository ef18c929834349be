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
  // At load neither the map's panel nor the return map's is in view (at
  // 1400 × 1000 the map's top 6 px show): the basin goes first
  // (bslip::schedule::first) and holds the map's lines back, so fullMs
  // counts from the map's start, that wait included; fillMs is the map's
  // own fill. The hold ends with the basin: it never outlasts the basin's
  // own time by more than a few frames (it is shorter by the time between
  // the two starts, which grows on a slow host).
  assert(runs.every((r) => r.heldMs > 0 && r.heldMs < r.fullMs && r.heldMs <= r.basinFullMs + 100 && r.basinHeldMs === 0), `held ${JSON.stringify(runs)}`);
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

test('the workers fill the map first while its panel is in view and the return map’s is not, else the basin', async () => {
  const page = await open('?preset=A');
  const done = () => page.waitForFunction(() => window.bslipPerf && window.bslipPerf.mapFullMs > 0 && window.bslipPerf.basinFullMs > 0, null, { timeout: 120000 });
  await done();
  const load = await page.evaluate(() => window.bslipPerf);
  assert(load.basinHeldMs === 0 && load.mapHeldMs > 0, `at load (neither in view) the basin goes first: map held ${load.mapHeldMs} ms, basin held ${load.basinHeldMs} ms`);
  // A new Es restarts both with `panel` scrolled to the `block` edge of the screen.
  const restart = async (panel, block, energy) => {
    await page.evaluate(([panel, block, energy]) => {
      document.querySelector(`[data-panel="${panel}"]`).scrollIntoView({ block });
      const e = document.getElementById('energy');
      e.value = energy;
      e.dispatchEvent(new Event('input', { bubbles: true }));
    }, [panel, block, energy]);
    await page.waitForFunction(() => !(window.bslipPerf.mapFullMs > 0), null, { timeout: 10000 });
    await done();
    return page.evaluate(() => window.bslipPerf);
  };
  // The map's panel at the bottom of the screen (the return map's below
  // it, out of view): the map goes first.
  const map = await restart('map', 'end', '820');
  assert(map.mapHeldMs === 0 && map.basinHeldMs > 0, `with the map in view it goes first: map held ${map.mapHeldMs} ms, basin held ${map.basinHeldMs} ms`);
  // The return map's panel in view, the map's above the screen: the basin goes first.
  const basin = await restart('returnmap', 'start', '816');
  assert(basin.basinHeldMs === 0 && basin.mapHeldMs > 0, `with the return map in view the basin goes first: basin held ${basin.basinHeldMs} ms, map held ${basin.mapHeldMs} ms`);
  const pick = (p) => ({ mapHeldMs: p.mapHeldMs, basinHeldMs: p.basinHeldMs, mapFullMs: p.mapFullMs, basinFullMs: p.basinFullMs });
  report.inViewFirst = { load: pick(load), mapInView: pick(map), returnmapInView: pick(basin) };
  await page._close();
});
