// The 816 J map's fill as the benchmarks time it (scripts/bench-pool.mjs,
// scripts/bench-engines.mjs): on a page already loaded, the first fill
// (`cold`), then in the same page the refill at 816 J after Es was moved to
// 820 J and back (`warm`: the workers' code compiled and tiered up by the
// fills before, as when a lecturer moves a slider). `page` is Playwright's
// or the e2e harness's (tests/e2e/engines.mjs): `evaluate` and
// `waitForFunction` alone.

/** `{ ms, busyMs, firstReadyMs }` from `window.bslipPerf` (docs/performance.md). */
const read = (page) => page.evaluate(() => ({
  ms: window.bslipPerf.mapFullMs,
  busyMs: window.bslipPerf.mapBusyMs,
  firstReadyMs: window.bslipPerf.mapFirstReadyMs,
}));

const done = (page) => page.waitForFunction(() => Number.isFinite(window.bslipPerf?.mapFullMs), null, { timeout: 180000 });

/** The first fill and the warm refill of the map on `page`. */
export async function coldAndWarm(page) {
  await done(page);
  const cold = await read(page);
  for (const energy of ['820', '816']) {
    await page.evaluate((energy) => {
      const e = document.getElementById('energy');
      e.value = energy;
      e.dispatchEvent(new Event('input', { bubbles: true }));
    }, energy);
    await page.waitForFunction(() => !Number.isFinite(window.bslipPerf?.mapFullMs), null, { timeout: 10000 });
    await done(page);
  }
  return { cold, warm: await read(page) };
}
