// End-to-end tests of the branches panel (issue 19, the page): the branch
// the page's worker follows is the one `bslip continue` prints, it follows
// the slider last moved, it never shows an old branch as current, and a
// click on the plot moves the slider there.
import { assert, near, cli, open, fpReady, test, shot, scrollTo, ALL, report } from './harness.mjs';

/** The changes `bslip continue` finds from A's parameters both ways over a slider's range. */
function cliChanges(alpha, k, energy, vary, lo, hi) {
  const run = (to) => cli(['continue', '--alpha', `${alpha}`, '--k', `${k}`, '--energy', `${energy}`, '--vary', vary, '--to', `${to}`, '--json']).changes;
  // The page lists the lower half backwards (in the branch's order from
  // the low end), then the upper half.
  return [...run(lo).reverse(), ...run(hi)].map((c) => ({ kind: c.kind, value: c.value }));
}

/** The page's branch once ready: what it varies and its changes (kind, value). */
async function pageBranch(page, vary) {
  await page.waitForFunction((v) => {
    const c = document.getElementById('branches');
    return c.dataset.state === 'ready' && c.dataset.vary === v;
  }, vary, { timeout: 60000 });
  return page.evaluate(() => [...document.querySelectorAll('#branch-changes li[data-kind]')].map((li) => ({ kind: li.dataset.kind, value: +li.dataset.value, text: li.textContent })));
}

function sameChanges(got, want, what) {
  assert(got.length === want.length, `${what}: ${JSON.stringify(got.map((c) => c.kind))} vs the CLI's ${JSON.stringify(want.map((c) => c.kind))}`);
  got.forEach((c, i) => {
    assert(c.kind === want[i].kind, `${what} ${i}: ${c.kind} vs ${want[i].kind}`);
    // The same code on the same numbers from a start that differs in the
    // last bits (the page's fixed point against the CLI's search), so
    // not bit for bit: a change is located to 1e-6 relative, a branch end
    // (where corrections stop converging, found by bisection) to 1e-5.
    const tol = c.kind === 'branch_end' ? 1e-5 : 1e-6;
    near(c.value, want[i].value, tol * Math.abs(want[i].value), `${what} ${c.kind}`);
  });
}

test('the branches panel follows A in k as bslip continue does, and each change is said', async () => {
  const page = await open('');
  await fpReady(page);
  await scrollTo(page, '#branches');
  const got = await pageBranch(page, 'k');
  const [lo, hi] = await page.evaluate(() => [+document.getElementById('k').min * 1000, +document.getElementById('k').max * 1000]);
  const t0 = performance.now();
  const want = cliChanges(69, 14000, 816, 'k', lo, hi);
  const nativeMs = performance.now() - t0;
  sameChanges(got, want, 'A in k');
  // Issue 19's bar: the branch in the page's worker ≤ 100 ms (here over
  // the slider's whole range, wider than the bar's 5–30 kN/m), against the
  // same two halves by the native CLI in the same run (its two processes'
  // start included).
  const workerMs = +(await page.evaluate(() => document.getElementById('branches').dataset.elapsedMs));
  assert(workerMs > 0, `the worker's time ${workerMs}`);
  report.branchAk = { range: [lo, hi], workerMs, nativeCliMs: +nativeMs.toFixed(1), ratio: +(workerMs / nativeMs).toFixed(2), barMs: 100 };
  // A is stable between the branch point and the Neimark–Sacker point, as
  // its readouts say; the sentences name the kind.
  const ns = got.find((c) => c.kind === 'neimark_sacker');
  assert(ns && ns.value > 14000 && /complex pair/.test(ns.text), `NS ${JSON.stringify(ns)}`);
  assert(got.some((c) => c.kind === 'period_doubling' && /−1/.test(c.text)), 'a period doubling said');
  await shot(page, 'branches-A-k');
  await page._close();
}, { engines: ALL });

test('moving α0 makes the branch one in α0, and the old branch is never shown meanwhile', async () => {
  const page = await open('?autoplay=0');
  await fpReady(page);
  await pageBranch(page, 'k');
  await page.focus('#alpha');
  for (let i = 0; i < 4; i++) await page.keyboard.press('ArrowRight');
  // Until the α0 branch is ready the panel shows no changes (no k branch
  // under α0's slider).
  for (let i = 0; i < 40; i++) {
    const s = await page.evaluate(() => {
      const c = document.getElementById('branches');
      return { state: c.dataset.state, vary: c.dataset.vary, n: document.querySelectorAll('#branch-changes li[data-kind]').length };
    });
    if (s.state === 'ready' && s.vary === 'alpha') break;
    assert(s.state !== 'ready' || s.vary === 'alpha', `a ready branch in ${s.vary} after α0 moved`);
    assert(s.state === 'ready' || s.n === 0, `${s.n} changes listed while ${s.state}`);
    await page.waitForTimeout(100);
  }
  const alpha = await page.evaluate(() => +document.getElementById('alpha').value);
  assert(alpha === 69.2, `α0 ${alpha}`);
  const got = await pageBranch(page, 'alpha');
  const [lo, hi] = await page.evaluate(() => [+document.getElementById('alpha').min, +document.getElementById('alpha').max]);
  sameChanges(got, cliChanges(69.2, 14000, 816, 'alpha', lo, hi), 'α0 at 69.2°');
  await page._close();
}, { engines: ALL });

test('a click on the branch moves the slider there and keeps the branch', async () => {
  const page = await open('?autoplay=0');
  await fpReady(page);
  await scrollTo(page, '#branches');
  await pageBranch(page, 'k');
  const click = (fx) => page.evaluate((fx) => {
    const c = document.getElementById('branches');
    const r = c.getBoundingClientRect();
    const x = r.left + fx * r.width;
    const y = r.top + 0.5 * r.height;
    c.dispatchEvent(new MouseEvent('click', { clientX: x, clientY: y, bubbles: true }));
  }, fx);
  const k = () => page.evaluate(() => +document.getElementById('k').value);
  await click(0.25);
  await page.waitForFunction(() => +document.getElementById('k').value !== 14, null, { timeout: 10000 });
  const k1 = await k();
  await click(0.75);
  await page.waitForFunction((k1) => +document.getElementById('k').value !== k1, k1, { timeout: 10000 });
  const k2 = await k();
  assert(k2 > k1 && k1 >= 2 && k2 <= 60, `k after clicks at 25 % and 75 % of the width: ${k1}, ${k2} kN/m`);
  // Moving k along its own branch asks for no new branch.
  const s = await page.evaluate(() => [document.getElementById('branches').dataset.state, document.getElementById('branches').dataset.vary]);
  assert(s[0] === 'ready' && s[1] === 'k', `after the clicks: ${s}`);
  await page._close();
});
