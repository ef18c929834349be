// End-to-end tests of the return map panel (issue #9): the apex section
// with the live apexes, pushes and clicks compared with `bslip step`, the
// basin filled coarse to fine by the map's workers compared with `bslip
// basin`, frame times while it fills, the ghost walker, the running
// cobweb, URL state and export.
import { assert, mainThreadFree, near, cli, cliStable, cliStep, frames, open, fpReady, readouts, test, report, download, CLI, ART, ALL } from './harness.mjs';
import { join } from 'node:path';
import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';

/** The return map canvas's test hooks. */
async function rm(page) {
  await frames(page);
  return await page.evaluate(() => {
    const d = { ...document.getElementById('returnmap').dataset };
    const pair = (s) => (s ? s.split(',').map(Number) : null);
    return {
      mode: d.mode,
      apexes: +d.apexes,
      first: pair(d.first),
      last: pair(d.last),
      trail: d.trail ? d.trail.split(';').map(pair) : [],
      computed: +d.computed,
      spacing: +d.spacing,
      complete: d.complete === 'true',
      cells: d.cells,
      graph: +d.graph,
      grid: d.grid,
      frame: pair(d.frame),
      cursor: pair(d.cursor),
      outcome: d.outcome,
      info: document.getElementById('rm-info').textContent,
      legend: [...document.querySelectorAll('#rm-legend li')].map((li) => li.textContent),
      points: [...document.querySelectorAll('#rm-points li')].map((li) => ({ text: li.textContent, words: li.dataset.words, stable: li.dataset.stable })),
    };
  });
}

const complete = (page, timeout = 30000) =>
  page.waitForFunction(() => document.getElementById('returnmap')?.dataset.complete === 'true', null, { timeout });

/** The page pixel (CSS px, for page.mouse) of the data point (x, y) of the panel's plot. */
async function pixelOf(page, x, y) {
  const r = await rm(page);
  const [left, top, width, height, x0, x1, y0, y1] = r.frame;
  const box = await page.locator('#returnmap').boundingBox();
  const dpr = await page.evaluate(() => window.devicePixelRatio);
  return {
    x: box.x + (left + ((x - x0) / (x1 - x0)) * width) / dpr,
    y: box.y + (top + ((y1 - y) / (y1 - y0)) * height) / dpr,
  };
}

/** Clicks the data point (x, y) of the panel's plot and waits for the walker's restart there (three apexes). */
async function clickSection(page, x, y) {
  await page.locator('#returnmap').scrollIntoViewIfNeeded();
  const at = await pixelOf(page, x, y);
  // The attribute as the page wrote it (Rust's digits, not JavaScript's).
  const old = await page.getAttribute('#returnmap', 'data-first');
  await page.mouse.click(at.x, at.y);
  await page.waitForFunction((o) => {
    const d = document.getElementById('returnmap').dataset;
    return d.first !== o && +d.apexes >= 3;
  }, old, { timeout: 20000 });
}

const dist = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1]);

test('return map: the section shows the live apexes; a push moves the dot and it walks back at A', async () => {
  const page = await open('?preset=A&speed=2');
  await fpReady(page);
  const ref = cliStable(69, 14000, 816);
  await page.waitForFunction(() => +document.getElementById('returnmap').dataset.apexes >= 4, null, { timeout: 20000 });
  let r = await rm(page);
  assert(r.mode === 'section', `mode ${r.mode}`);
  // The first dot is the start (the stable fixed point), the others the apexes of the live run.
  near(r.first[0], ref.dx, 1e-9, 'first apex dx');
  near(r.first[1], ref.y, 1e-9, 'first apex y');
  for (const p of r.trail) assert(dist(p, [ref.dx, ref.y]) < 1e-7, `an apex at the fixed point: ${p}`);
  // The fixed points are listed with the CLI's words.
  const all = cli(['fixed-points', '--alpha', '69', '--k', '14000', '--energy', '816', '--json']).fixed_points.filter((f) => f.gait === 'walking');
  assert(r.points.length === all.length, `points: ${JSON.stringify(r.points)}`);
  all.forEach((f, i) => {
    assert(r.points[i].words === f.stability.sentence, `#${i + 1} words "${r.points[i].words}" vs "${f.stability.sentence}"`);
    assert(r.points[i].stable === `${f.stable}`, `#${i + 1} stable`);
    assert(r.points[i].text.includes(`|λ|max = ${f.max_abs_eigenvalue.toFixed(3)}`), r.points[i].text);
  });
  const words = await page.textContent('#stability-words');
  assert(words === ref.stability.sentence, `readout words "${words}" vs "${ref.stability.sentence}"`);
  // A push of +5 mm: a dot 5 mm above the fixed point, then the walk back.
  const before = r.apexes;
  await page.click('#push');
  await page.waitForFunction((n) => +document.getElementById('returnmap').dataset.apexes >= n + 4, before, { timeout: 20000 });
  r = await rm(page);
  const jumped = r.trail.findIndex((p) => p[1] - ref.y > 0.004);
  assert(jumped > 0, `a pushed apex in the trail: ${JSON.stringify(r.trail)}`);
  const pushed = r.trail[jumped];
  near(pushed[1] - r.trail[jumped - 1][1], 0.005, 1e-12, 'the jump is the push height');
  // The apexes after the push are those of `bslip step` iterated from the pushed apex.
  let s = { dx: pushed[0], y: pushed[1] };
  for (let k = jumped + 1; k < Math.min(r.trail.length, jumped + 4); k++) {
    const c = cliStep(69, 14000, 816, s);
    assert(c.ok, `the CLI steps from ${JSON.stringify(s)}`);
    near(r.trail[k][0], c.next.dx, 1e-8, `apex ${k - jumped} after the push: dx`);
    near(r.trail[k][1], c.next.y, 1e-8, `apex ${k - jumped} after the push: y`);
    s = { dx: r.trail[k][0], y: r.trail[k][1] };
  }
  // And it returns: about 31 steps halve the disturbance (|λ|max 0.978).
  const d0 = dist(pushed, [ref.dx, ref.y]);
  await page.waitForFunction(
    ([fx, fy, d]) => {
      const t = document.getElementById('returnmap').dataset.last.split(',').map(Number);
      return Math.hypot(t[0] - fx, t[1] - fy) < 0.6 * d;
    },
    [ref.dx, ref.y, d0],
    { timeout: 60000 },
  );
  const st = await readouts(page);
  assert(st.statusKey === 'walking', `still walking: ${st.status}`);
  await page.locator('.returnmap-panel').screenshot({ path: join(ART, 'returnmap-push.png') });
  await page._close();
});

test('return map: a click on the section restarts there, and the apexes match bslip step and bslip basin', async () => {
  const page = await open('?preset=A&speed=2');
  await fpReady(page);
  await complete(page);
  await clickSection(page, 0.03, 0.962);
  let r = await rm(page);
  // The start is the clicked cell's apex state (the grid's), the cursor's too.
  near(r.first[0], 0.03, 0.004, 'clicked dx');
  near(r.first[1], 0.962, 0.0007, 'clicked y');
  assert(dist(r.first, r.cursor) === 0, `start ${r.first} is the cursor's cell ${r.cursor}`);
  let s = { dx: r.first[0], y: r.first[1] };
  for (let k = 1; k < r.trail.length && k < 4; k++) {
    const c = cliStep(69, 14000, 816, s);
    assert(c.ok, `CLI step ${k}`);
    near(r.trail[k][0], c.next.dx, 1e-8, `apex ${k} dx`);
    near(r.trail[k][1], c.next.y, 1e-8, `apex ${k} y`);
    s = { dx: r.trail[k][0], y: r.trail[k][1] };
  }
  // The readouts show the run from there (not the fixed point start).
  const st = await readouts(page);
  assert(/walking|fell|took off|stumbled/.test(st.status), st.status);
  // Keyboard: arrows move the cursor, Enter starts from it.
  await page.focus('#returnmap');
  await page.keyboard.press('ArrowLeft');
  await page.keyboard.press('ArrowUp');
  r = await rm(page);
  const moved = r.cursor;
  assert(moved && dist(moved, r.first) > 0, `cursor moved: ${moved} from ${r.first}`);
  await page.keyboard.press('Enter');
  await page.waitForFunction((c) => document.getElementById('returnmap').dataset.first === c, `${moved[0]},${moved[1]}`, { timeout: 5000 });
  // The cursor's outcome, where computed, is bslip basin's for that single cell.
  r = await rm(page);
  if (r.outcome) {
    const out = execFileSync(CLI, ['basin', '--alpha', '69', '--k', '14000', '--energy', '816', '--dx', `${moved[0]}`, '--y', `${moved[1]}`, '--csv'], { encoding: 'utf8' });
    const row = out.trim().split('\n')[1].split(',');
    const [kind, a, b] = r.outcome.split(',').map(Number);
    const want = { converged: 0, failed: 1, wandering: 2 }[row[2]];
    assert(kind === want, `cursor outcome ${r.outcome} vs CLI ${row}`);
    if (kind === 0) assert(a === +row[3] && b === +row[4], `converged ${r.outcome} vs ${row}`);
    if (kind === 1) assert(b === +row[4], `failed step ${r.outcome} vs ${row}`);
  }
  await page._close();
});

/**
 * The basin's CSV export against `bslip basin` at (α0, k, Es) on the same
 * grid: the cells the workers computed as the CLI's, nearly all inferred
 * cells with the CLI's outcome; then, once the check has computed every
 * cell, the whole grid as the CLI's, cell by cell. Resolves to what it
 * measured (report.basin's agreement and check).
 */
async function basinAsCli(page, [alpha, k, energy]) {
  const r = await rm(page);
  const [dx, y] = r.grid.split(',');
  const csv = await download(page, '#rm-csv');
  const rows = csv.text.trim().split('\n');
  assert(rows[0] === 'dx,y,outcome,target,steps,failure,computed', rows[0]);
  const ref = execFileSync(CLI, ['basin', '--alpha', `${alpha}`, '--k', `${k}`, '--energy', `${energy}`, '--dx', dx, '--y', y, '--csv'], { encoding: 'utf8', maxBuffer: 1 << 26 }).trim().split('\n');
  assert(ref.length === rows.length, `cells: page ${rows.length - 1}, CLI ${ref.length - 1}`);
  let computedSame = 0, computedAll = 0, inferredSame = 0;
  for (let i = 1; i < rows.length; i++) {
    const p = rows[i].split(',');
    const c = ref[i].split(',');
    assert(p[0] === c[0] && p[1] === c[1], `cell ${i}: page (${p[0]}, ${p[1]}) vs CLI (${c[0]}, ${c[1]})`);
    const same = p.slice(2, 6).join() === c.slice(2, 6).join();
    const sameClass = p[2] === c[2] && p[3] === c[3] && p[5] === c[5];
    if (p[6] === '1') {
      computedAll++;
      if (same) computedSame++;
    } else if (sameClass) inferredSame++;
  }
  assert(computedSame === computedAll, `computed cells as the CLI's: ${computedSame} of ${computedAll}`);
  const inferred = rows.length - 1 - computedAll;
  const agreement = { computed: computedAll, inferred, inferredSameOutcome: +(inferredSame / Math.max(1, inferred)).toFixed(4) };
  assert(inferredSame >= 0.98 * inferred, `inferred cells with the CLI's outcome: ${inferredSame} of ${inferred}`);
  // Then the check computes every cell the refinement left: the whole grid
  // as the CLI's, cell by cell.
  await page.waitForFunction(() => document.getElementById('returnmap').dataset.checked === 'true', null, { timeout: 90000 });
  const checked = (await download(page, '#rm-csv')).text.trim().split('\n');
  assert(checked.length === ref.length, `cells after the check: ${checked.length - 1}`);
  let differ = 0;
  for (let i = 1; i < checked.length; i++) {
    const p = checked[i].split(',');
    assert(p[6] === '1', `cell ${i} not computed after the check: ${checked[i]}`);
    if (p.slice(0, 6).join() !== ref[i].split(',').slice(0, 6).join()) differ++;
  }
  assert(differ === 0, `after the check, ${differ} of ${checked.length - 1} cells differ from the CLI's`);
  await page.waitForFunction(() => window.bslipPerf.basinCheckedMs > 0, null, { timeout: 5000 });
  return { agreement, check: { cells: checked.length - 1, checkedMs: await page.evaluate(() => window.bslipPerf.basinCheckedMs) } };
}

// The share of every engine: the basin at C, coarse to fine, then checked,
// as `bslip basin` (the panel with the stage only: no α0 × k map to wait for).
test('return map: the basin at C fills coarse to fine in the workers and, checked, is bslip basin\'s cell by cell', async () => {
  const page = await open('?preset=C&panels=stage,returnmap');
  await fpReady(page);
  const spacings = [];
  const t0 = Date.now();
  for (;;) {
    const d = await page.evaluate(() => ({ ...document.getElementById('returnmap').dataset }));
    if (+d.computed > 0 && spacings.at(-1) !== +d.spacing) spacings.push(+d.spacing);
    if (d.complete === 'true') break;
    assert(Date.now() - t0 < 60000, `the basin did not complete within 60 s: ${JSON.stringify(d)}`);
    await page.waitForTimeout(20);
  }
  assert(spacings.every((v, i) => i === 0 || v <= spacings[i - 1]) && spacings.at(-1) === 1, `coarse to fine: ${spacings}`);
  const measured = await basinAsCli(page, [76.5, 20000, 816]);
  const full = await page.evaluate(() => window.bslipPerf.basinFullMs);
  report.basinShare = { ...measured, spacings, fullMs: full };
  await page._close();
}, { engines: ALL });

test('return map: the basin fills coarse to fine in the workers, agrees with bslip basin, the main thread free', async () => {
  const page = await open('?preset=A');
  await fpReady(page);
  await complete(page);
  const atLoad = await page.evaluate(() => window.bslipPerf);
  report.basinAtLoad = { firstMs: atLoad.basinFirstMs, fullMs: atLoad.basinFullMs };
  // The page's frames without a basin filling, for comparison (the
  // machine may be shared: then every frame is slower).
  await page.evaluate(() => { window.bslipPerfReset = true; });
  await page.waitForTimeout(1500);
  const idle = await page.evaluate(() => window.bslipPerf);
  report.basinIdleFrames = { workP95PlainMs: idle.workP95PlainMs, workMaxPlainMs: idle.workMaxPlainMs, workMedianMs: idle.workMedianMs };
  const runs = [];
  for (const preset of ['B', 'C', 'A', 'B', 'C']) {
    // Fresh frame statistics and a JS-side frame clock from the preset click on.
    await page.evaluate(() => {
      window.bslipPerfReset = true;
      window.__gaps = [];
      let last = performance.now();
      window.__tick = true;
      const tick = (t) => {
        window.__gaps.push(t - last);
        last = t;
        if (window.__tick) requestAnimationFrame(tick);
      };
      requestAnimationFrame(tick);
    });
    const fill = await page.getAttribute('#returnmap', 'data-fill');
    await page.click(`[data-preset="${preset}"]`);
    const spacings = [];
    const computed = [];
    const t0 = Date.now();
    while (Date.now() - t0 < 30000) {
      const d = await page.evaluate(() => ({ ...document.getElementById('returnmap').dataset, full: window.bslipPerf?.basinFullMs }));
      if (d.fill === fill) {
        await page.waitForTimeout(10); // the new fill has not been drawn yet
        continue;
      }
      if (+d.computed > 0) {
        spacings.push(+d.spacing);
        computed.push(+d.computed);
      }
      if (d.complete === 'true' && d.full > 0) break;
      await page.waitForTimeout(20);
    }
    // bslipPerf as published when the basin completed (the fill's frames).
    const perf = await page.evaluate(() => {
      window.__tick = false;
      return { ...window.bslipPerf, gaps: window.__gaps };
    });
    assert(spacings.length > 1 && spacings.every((s, i) => i === 0 || s <= spacings[i - 1]), `spacing never grows: ${spacings}`);
    assert(computed.every((c, i) => i === 0 || c >= computed[i - 1]), 'cells only accumulate');
    assert(spacings[spacings.length - 1] === 1 && spacings[0] > 1, `coarse (${spacings[0]}) to fine (1)`);
    const gaps = perf.gaps.slice(1).sort((a, b) => a - b);
    runs.push({
      preset,
      firstMs: perf.basinFirstMs,
      fullMs: perf.basinFullMs,
      workMaxMs: perf.workMaxMs,
      workMaxPlainMs: perf.workMaxPlainMs,
      workP95PlainMs: perf.workP95PlainMs,
      // The largest of each part of a frame (ms): beforeStage counts from the
      // frame's start (the rAF time) and so holds the worker replies and
      // input handled before the frame's callback ran (mapReply: the
      // largest reply of a map worker).
      parts: {
        update: perf.returnmapUpdateMaxMs, draw: perf.returnmapDrawMaxMs, beforeMap: perf.beforeMapMaxMs,
        beforeStage: perf.beforeStageMaxMs, stage: perf.stageMaxMs, plots: perf.plotsMaxMs, pattern: perf.patternMaxMs,
        mapReply: perf.mapReplyMaxMs, readouts: perf.readoutsMaxMs,
      },
      workMedianMs: perf.workMedianMs,
      ownMedianMs: perf.ownMedianMs,
      intervalMedianMs: gaps[gaps.length >> 1],
      intervalMaxMs: gaps[gaps.length - 1],
      intervalP95Ms: gaps[Math.floor(gaps.length * 0.95)],
      frames: gaps.length,
      cells: computed[computed.length - 1],
    });
    // The animation runs on while the basin fills and the page's own work
    // per frame stays a small part of each frame. The bar, one
    // frame (≤ 17 ms at 60 Hz) between frames, is reported in barsMet:
    // on a shared machine the interval measures its load as well.
    mainThreadFree(perf.ownMedianMs, gaps[gaps.length >> 1], `while the basin filled (${preset})`);
    runs[runs.length - 1].workP95IdleMs = idle.workP95PlainMs;
  }
  const median = (k) => runs.map((r) => r[k]).sort((a, b) => a - b)[runs.length >> 1];
  report.basin = {
    runs,
    firstMsMedian: median('firstMs'),
    fullMsMedian: median('fullMs'),
    intervalMedianMs: median('intervalMedianMs'),
    intervalMaxMsMedian: median('intervalMaxMs'),
    workMaxMsMedian: median('workMaxMs'),
    workMaxPlainMsMedian: median('workMaxPlainMs'),
    workP95PlainMsMedian: median('workP95PlainMs'),
    barsMet: { first: median('firstMs') <= 500, full: median('fullMs') <= 4000, interval: median('intervalMedianMs') <= 17 },
  };
  // The exported grid against `bslip basin` on the same grid (the last preset, C).
  Object.assign(report.basin, await basinAsCli(page, [76.5, 20000, 816]));
  await page.waitForTimeout(100);
  const info = await page.textContent('#rm-info');
  assert(/every one computed/.test(info), `the panel says the basin is checked: ${info}`);
  // The panel as PNG.
  const png = page.waitForEvent('download');
  await page.click('#rm-png');
  assert((await png).suggestedFilename() === 'bslip-returnmap.png', 'PNG download');
  await page.locator('.returnmap-panel').screenshot({ path: join(ART, 'returnmap-C.png') });
  await page._close();
});

test('return map: hidden, the basin posts no work and its check pauses; shown again, the check goes on', async () => {
  // Counts the basin batches the page posts to its workers (packed
  // requests whose tag is 3: web::state::protocol).
  const count = () => {
    window.bslipTestBasinPosts = 0;
    const post = Worker.prototype.postMessage;
    Worker.prototype.postMessage = function (m, ...rest) {
      if (m instanceof Float64Array && m[0] === 3) window.bslipTestBasinPosts += 1;
      return post.call(this, m, ...rest);
    };
  };
  // Without the map, the check is not held back: it follows full resolution.
  const page = await open('?preset=C&panels=stage,returnmap', { init: count });
  await page.waitForFunction(() => document.getElementById('returnmap').dataset.complete === 'true', null, { timeout: 30000 });
  const panels = (list) => page.evaluate((list) => window.postMessage({ type: 'bslip:panels', list }, location.origin), list);
  await panels('stage');
  await frames(page, 2);
  const atHide = await page.evaluate(() => ({ posts: window.bslipTestBasinPosts, checked: document.getElementById('returnmap').dataset.checked }));
  assert(atHide.checked === 'false', 'the check was still to do when the panel was hidden');
  // The batches in flight come back; nothing new goes out.
  await page.waitForTimeout(2500);
  await frames(page, 10);
  const hidden = await page.evaluate(() => window.bslipTestBasinPosts);
  assert(hidden === atHide.posts, `batches posted while hidden: ${hidden - atHide.posts}`);
  await panels('stage,returnmap');
  await page.waitForFunction(() => document.getElementById('returnmap').dataset.checked === 'true', null, { timeout: 60000 });
  const shown = await page.evaluate(() => window.bslipTestBasinPosts);
  assert(shown > hidden, `batches after showing again: ${shown - hidden}`);
  report.hiddenBasin = { postsBeforeHide: atHide.posts, postsWhileHidden: hidden - atHide.posts, postsAfter: shown - hidden };
  await page._close();
});

test('return map: the ghost appears, follows the fixed point orbit and disappears', async () => {
  const page = await open('?preset=A');
  await fpReady(page);
  const ghost = () => page.evaluate(() => ({ on: document.getElementById('stage').dataset.ghost, x: +document.getElementById('stage').dataset.ghostX, pressed: document.getElementById('ghost').getAttribute('aria-pressed') }));
  await frames(page, 3);
  assert((await ghost()).on === 'off', 'no ghost by default');
  await page.click('#ghost');
  await frames(page, 3);
  let g = await ghost();
  assert(g.on === 'on' && g.pressed === 'true', `ghost on: ${JSON.stringify(g)}`);
  const x0 = g.x;
  await page.waitForTimeout(1000);
  g = await ghost();
  assert(g.x > x0 + 0.5, `the ghost walks: ${x0} → ${g.x}`);
  // Its state is in the share link.
  await page.click('#share');
  const link = await page.inputValue('#share-text');
  assert(link.includes('ghost=1'), link);
  await page.locator('#stage').screenshot({ path: join(ART, 'ghost.png') });
  await page.click('#ghost');
  await frames(page, 3);
  g = await ghost();
  assert(g.on === 'off' && g.pressed === 'false', `ghost off: ${JSON.stringify(g)}`);
  await page._close();
  // From the URL.
  const p2 = await open('?preset=A&ghost=1');
  await fpReady(p2);
  await p2.waitForFunction(() => document.getElementById('stage').dataset.ghost === 'on', null, { timeout: 10000 });
  await p2._close();
});

test('return map: running shows the cobweb of R(y) with the live iterates and the basin band', async () => {
  const page = await open('?preset=running');
  await fpReady(page);
  await complete(page);
  await page.waitForFunction(() => +document.getElementById('returnmap').dataset.apexes >= 3, null, { timeout: 20000 });
  const r = await rm(page);
  assert(r.mode === 'cobweb', `mode ${r.mode}`);
  assert(r.graph >= 100, `graph points ${r.graph}`);
  assert(/^1x\d+$/.test(r.cells), `a band of y cells: ${r.cells}`);
  const ref = cliStable(68, 20000, 1785, 'running');
  near(r.first[1], ref.y, 1e-9, 'the start is the running fixed point');
  assert(r.points.some((p) => p.stable === 'true' && p.words === ref.stability.sentence), JSON.stringify(r.points));
  assert(r.legend.some((l) => l.startsWith('arrives at #1')), `legend ${r.legend}`);
  // Start from a clicked height: the staircase's iterates are `bslip step --gait running`'s.
  await clickSection(page, 1.05, 1.05);
  const r2 = await rm(page);
  near(r2.first[1], 1.05, 0.01, 'clicked height');
  let y = r2.first[1];
  for (let k = 1; k < 3; k++) {
    const c = cliStep(68, 20000, 1785, { y, gait: 'running' });
    assert(c.ok, `CLI running step from ${y}`);
    near(r2.trail[k][1], c.next.y, 1e-8, `iterate ${k}`);
    y = r2.trail[k][1];
  }
  await page.locator('.returnmap-panel').screenshot({ path: join(ART, 'returnmap-running.png') });
  await page._close();
});

test('return map: the view, N and the ghost are URL state; bad values are refused with a notice', async () => {
  const page = await open('?preset=A&section=-0.1,0.1,0.95,0.99&basin_n=10&ghost=1');
  await fpReady(page);
  await complete(page);
  const r = await rm(page);
  const [dx, y] = r.grid.split(',');
  assert(dx.startsWith('-0.1:0.1:') && y.startsWith('0.95:0.99:'), `grid ${r.grid}`);
  assert((await page.inputValue('#rm-steps')) === '10', 'N = 10');
  assert(r.info.includes('N = 10'), r.info);
  await page.click('#share');
  const link = await page.inputValue('#share-text');
  for (const part of ['section=-0.1,0.1,0.95,0.99', 'basin_n=10', 'ghost=1']) assert(link.includes(part), `${part} in ${link}`);
  // Zoom in: a smaller view about the stable fixed point, in the link too.
  await page.click('#rm-zoom-in');
  await complete(page);
  const z = (await rm(page)).grid.split(',')[0].split(':').map(Number);
  near(z[1] - z[0], 0.1, 1e-9, 'zoomed Δx range');
  await page.click('#rm-whole');
  await page._close();
  const bad = await open('?section=1,0,2&basin_n=0');
  const st = await fpReady(bad);
  assert(st.notices.some((n) => n.startsWith('ignored section')), st.notice);
  assert(st.notices.some((n) => n === 'basin_n = 0 is outside 1–500: using 1'), st.notice);
  await bad._close();
});
