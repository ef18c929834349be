// The frame with every panel shown and playing, the maps done (issue #18's
// bar: frame interval ≤ 17 ms median, Chromium and Firefox): the interval
// and the work of the page's frames (window.bslipPerf), the interval also
// counted by a requestAnimationFrame loop of the test's own in the same
// window (a second method), each panel's draws (count and median time), and
// each named part's share of the mean frame.
// Reported in artifacts/e2e[/engine]/measurements.json as `framePlaying`;
// timings depend on the machine and its load, so the bar is reported, not
// asserted; the test checks the loop runs and both counts agree.
import { assert, open, fpReady, test, report, ALL } from './harness.mjs';

const PANELS = ['stage', 'plots', 'pattern', 'map', 'returnmapDraw', 'branches'];

test('frame: every panel playing, the maps done', async () => {
  const page = await open('');
  await fpReady(page);
  await page.waitForFunction(() => window.bslipPerf && window.bslipPerf.mapFullMs > 0 && window.bslipPerf.basinCheckedMs > 0, null, { timeout: 180000 });
  await page.waitForTimeout(1000);
  // The page's statistics afresh from its next frame, and the test's own
  // rAF loop over the same 6 s.
  const own = await page.evaluate(() => new Promise((done) => {
    window.bslipPerfReset = true;
    const gaps = [];
    let last = null;
    const t0 = performance.now();
    const tick = (t) => {
      if (last !== null) gaps.push(t - last);
      last = t;
      if (t - t0 < 6000) requestAnimationFrame(tick);
      else done(gaps);
    };
    requestAnimationFrame(tick);
  }));
  await page.waitForTimeout(600); // the page publishes every 30 frames
  const perf = await page.evaluate(() => window.bslipPerf);
  await page._close();
  own.sort((a, b) => a - b);
  const ownMedian = own[own.length >> 1];
  const panels = {};
  for (const p of PANELS) panels[p] = { draws: perf[`${p}Draws`] ?? 0, medianMs: perf[`${p}DrawsMedianMs`] ?? null, maxMs: perf[`${p}MaxMs`] ?? null };
  report.framePlaying = {
    intervalMedianMs: perf.intervalMedianMs,
    workMedianMs: perf.workMedianMs,
    intervalMaxMs: perf.intervalMaxMs,
    workMaxMs: perf.workMaxMs,
    samples: perf.samples,
    rafIntervalMedianMs: ownMedian,
    rafFrames: own.length,
    workMeanMs: perf.workMeanMs,
    // Each named part's share of the mean frame (ms per frame).
    perFrameMs: Object.fromEntries(Object.entries(perf).filter(([k]) => k.endsWith('PerFrameMs')).map(([k, v]) => [k.replace(/PerFrameMs$/, ''), v])),
    panels,
    barMet: perf.intervalMedianMs <= 17,
  };
  assert(perf.samples > 60 && perf.workMedianMs > 0, `frame loop: ${JSON.stringify(perf)}`);
  // Both count the same vsyncs: the page's rAF and the test's.
  assert(Math.abs(perf.intervalMedianMs - ownMedian) <= 0.25 * ownMedian + 1, `interval: page ${perf.intervalMedianMs}, rAF ${ownMedian}`);
  // Playing: the stage and the live plots are drawn on most frames.
  assert(panels.stage.draws > 0.5 * perf.samples && panels.plots.draws > 0.5 * perf.samples, `draws: ${JSON.stringify(panels)}`);
}, { engines: ALL });
