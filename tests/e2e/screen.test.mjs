// The first screen (issue 18): at the usual projector and laptop sizes the
// default layout shows the sliders, the animation and the live plots
// without scrolling, and the stage fills its panel (no dead band).
import { assert, fpReady, open, shot, test } from './harness.mjs';

async function boxes(page) {
  return await page.evaluate(() => {
    const box = (sel) => {
      const r = document.querySelector(sel).getBoundingClientRect();
      return { top: r.top, bottom: r.bottom, left: r.left, right: r.right, height: r.height };
    };
    return {
      vw: innerWidth,
      vh: innerHeight,
      scrollY,
      sliders: ['#alpha', '#k', '#energy'].map(box),
      controls: box('.controls'),
      stagePanel: box('.stage-panel'),
      stage: box('#stage'),
      plotsPanel: box('.plots-panel'),
      plots: box('#plots'),
    };
  });
}

test('first screen: sliders, stage and live plots in the viewport at 1280 × 720 and 1366 × 768', async () => {
  for (const [w, h] of [[1280, 720], [1366, 768]]) {
    const page = await open('', { viewport: { width: w, height: h } });
    await fpReady(page);
    const b = await boxes(page);
    const inside = (r, what) =>
      assert(r.top >= 0 && r.left >= 0 && r.bottom <= b.vh && r.right <= b.vw,
        `${w}×${h}: ${what} at ${JSON.stringify(r)} is not inside the ${b.vw}×${b.vh} viewport`);
    b.sliders.forEach((s, i) => inside(s, `slider ${i + 1}`));
    inside(b.stagePanel, 'the stage panel');
    inside(b.plotsPanel, 'the live plots panel');
    assert(b.stage.height >= 200 && b.plots.height >= 200, `${w}×${h}: stage ${b.stage.height} px, plots ${b.plots.height} px tall`);
    // No dead band: each canvas fills its panel but for the panel's padding.
    for (const [c, p, what] of [[b.stage, b.stagePanel, 'stage'], [b.plots, b.plotsPanel, 'plots']]) {
      const band = p.bottom - c.bottom;
      assert(band <= 16, `${w}×${h}: ${band.toFixed(0)} px of the ${what} panel below its canvas`);
    }
    await shot(page, `first-screen-${w}x${h}`);
    await page._close();
  }
});
