// End-to-end tests of the page as served: presets, controls, keyboard, URLs,
// workers, sub-path, disk, themes, frame time and sizes, the map.
import {
  assert, near, cli, cliStable, cliStep, cliSteps, frames, open, fpReady, readouts, parseFp, shot, paused,
  test, report, errors, openPages, DIST, CLI, ART, ROOT, server, browser, ALL, box, scrollTo,
} from './harness.mjs';
import { execFileSync } from 'node:child_process';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
import { dirname, join, resolve } from 'node:path';

test('preset A walks stably at the speed bslip fixed-points prints', async () => {
  const page = await open('');
  const r = await fpReady(page);
  const ref = cliStable(69, 14000, 816);
  assert(r.stable === 'true' && r.stability === 'stable', `stability ${r.stability}`);
  const fp = parseFp(r.fp);
  near(fp.y, ref.y, 6e-5, 'y*');
  near(fp.dx, ref.dx, 6e-5, 'dx*');
  const speed = parseFloat(/([0-9.]+) m\/s/.exec(r.note)[1]);
  near(speed, ref.speed, 6e-4, 'steady-state speed');
  assert(r.eigen.includes(ref.max_abs_eigenvalue.toFixed(4)), `|λ| ${r.eigen} vs ${ref.max_abs_eigenvalue}`);
  await page.waitForFunction(() => /walking \([3-9]|walking \(\d\d/.test(document.getElementById('gait-status').textContent), null, { timeout: 15000 });
  const live = parseFloat((await readouts(page)).speed);
  near(live, ref.speed, 2e-3, 'live speed of the animation');
  await shot(page, 'preset-A');
  await page._close();
}, { engines: ALL });

test('each preset shows the gait the core computes for it', async () => {
  const page = await open('');
  await fpReady(page);
  // The buttons' titles are the model's presets (studies::presets), not the page's copy.
  const titles = await page.evaluate(() => [...document.querySelectorAll('[data-preset]')].map((b) => b.title));
  assert(titles.length === 4 && titles[0].startsWith('α0 69°, k 14 kN/m, Es 816 J: ') && titles[3].startsWith('α0 68°, k 20 kN/m, Es 1785 J: '), `preset titles: ${titles}`);
  for (const [name, a, k, e, gait] of [['B', 73, 14000, 816, 'walking'], ['C', 76.5, 20000, 816, 'walking'], ['running', 68, 20000, 1785, 'running'], ['A', 69, 14000, 816, 'walking']]) {
    await page.click(`[data-preset="${name}"]`);
    await page.waitForFunction((want) => +document.getElementById('alpha').value === want, a);
    const r = await fpReady(page);
    const ref = cliStable(a, k, e, gait);
    assert(ref, `the CLI finds a stable ${gait} point for ${name}`);
    const fp = parseFp(r.fp);
    assert(r.stable === 'true', `${name}: ${r.fp} ${r.stability}`);
    near(fp.y, ref.y, 6e-5, `${name} y*`);
    if (gait === 'walking') near(fp.dx, ref.dx, 6e-5, `${name} dx*`);
    assert(r.note.includes(ref.symmetric ? 'symmetric' : 'asymmetric'), `${name}: ${r.note}`);
    assert(r.note.includes(`${ref.peaks} GRF peak`), `${name} peaks: ${r.note}`);
    await page.waitForFunction((g) => document.getElementById('gait-status').dataset.status === g, gait, { timeout: 15000 });
    await shot(page, `preset-${name}`);
  }
  await page._close();
}, { engines: ALL });

test('every slider and number input changes the state', async () => {
  const page = await open('?autoplay=0');
  let r = await fpReady(page);
  // α0 by keyboard on the slider.
  await page.focus('#alpha');
  for (let i = 0; i < 10; i++) await page.keyboard.press('ArrowRight');
  r = await fpReady(page);
  assert(parseFloat(r.alpha) === 69.5, `alpha slider ${r.alpha}`);
  assert(parseFloat(await page.inputValue('#alpha-num')) === 69.5, 'the number box follows the slider');
  const ref = cliStable(69.5, 14000, 816);
  near(parseFp(r.fp).y, ref.y, 6e-5, 'y* at 69.5°');
  // k by its number box.
  await page.fill('#k-num', '20');
  await page.press('#k-num', 'Enter');
  r = await fpReady(page);
  assert(parseFloat(r.k) === 20, `k slider ${r.k}`);
  near(parseFloat(r.kHat), 20000 / (80 * 9.81), 0.006, 'k̂');
  // Es by its slider.
  await page.focus('#energy');
  await page.keyboard.press('ArrowRight');
  r = await fpReady(page);
  assert(r.energy === '817', `energy ${r.energy}`);
  near(parseFloat(r.eHat), 817 / (80 * 9.81), 0.0006, 'Ês');
  // Out of range in a number box: clamped with a notice.
  await page.fill('#alpha-num', '120');
  await page.press('#alpha-num', 'Enter');
  r = await readouts(page);
  assert(parseFloat(r.alpha) === 89 && /outside/.test(r.notice) && !r.noticeHidden, `clamp: ${r.alpha} ${r.notice}`);
  // Garbage in a number box: reverted with a notice.
  await page.fill('#k-num', '');
  await page.type('#k-num', '1e');
  await page.press('#k-num', 'Tab');
  r = await readouts(page);
  assert(parseFloat(r.k) === 20, `garbage leaves k at ${r.k}`);
  // Apex-height start: the apex box restarts the run from that height, as
  // the CSV of the plotted samples shows (its first row is the start).
  await page.click('[data-preset="A"]');
  await fpReady(page);
  await page.click('input[name=start][value=apex]');
  await page.fill('#apex-y-num', '0.975');
  await page.press('#apex-y-num', 'Enter');
  assert((await page.inputValue('#apex-y')) === '0.975', 'apex slider');
  await paused(page);
  await page.click('#reset');
  const [csv] = await Promise.all([page.waitForEvent('download'), page.click('#export-csv')]);
  const rows = readFileSync(await csv.path(), 'utf8').trim().split('\n');
  const first = rows[1].split(',');
  assert(rows.length === 2 && +first[0] === 0 && +first[2] === 0.975 && +first[1] === 0, `the run starts at the apex (0, 0.975): ${rows[1]}`);
  // The first apex is bslip step's: the live speed is its x over its time.
  await page.click('#step-apex');
  const stepRef = cliStep(69, 14000, 816, { dx: 0, y: 0.975 });
  const apexEvent = stepRef.step.events.find((e) => e.event === 'apex');
  r = await readouts(page);
  near(parseFloat(r.speed), apexEvent.x / apexEvent.time, 1.5e-3, 'speed of the first step from y = 0.975');
  near(r.time, apexEvent.time, 1e-4, 'time of the first apex from y = 0.975');
  // Playback speed: the simulated clock runs at 0.5× the wall clock's rate of 1×.
  const rate = async () => page.evaluate(() => new Promise((done) => {
    const read = () => [parseFloat(document.getElementById('stage').dataset.time), performance.now()];
    requestAnimationFrame(() => {
      const [s0, w0] = read();
      setTimeout(() => requestAnimationFrame(() => {
        const [s1, w1] = read();
        done((s1 - s0) / ((w1 - w0) / 1000));
      }), 1500);
    });
  }));
  await page.click('#play');
  const r1 = await rate();
  await page.selectOption('#speed', '0.5');
  const rHalf = await rate();
  assert((await readouts(page)).statusKey === 'walking', 'still walking while the rate was measured');
  assert(r1 > 0.7 && r1 < 1.05 && Math.abs(rHalf / r1 - 0.5) < 0.08, `speed 1×: ${r1.toFixed(3)} s/s, 0.5×: ${rHalf.toFixed(3)} s/s`);
  // Gait: running from the same apex. The readouts switch to running (no
  // Δx*), and the page's verdict on the run is bslip step's.
  await page.selectOption('#gait', 'running');
  r = await fpReady(page);
  const runFps = cli(['fixed-points', '--alpha', '69', '--k', '14000', '--energy', '816', '--gait', 'running', '--json']).fixed_points;
  if (runFps.length === 0) {
    assert(r.fp === 'no running fixed point' && r.stability === 'no periodic gait', `gait select: ${r.fp} / ${r.stability}`);
  } else {
    assert(/^y\* = [0-9.]+ m$/.test(r.fp), `gait select: ${r.fp}`);
  }
  const runRef = cliStep(69, 14000, 816, { y: 0.975, gait: 'running' });
  await page.waitForFunction(() => document.getElementById('gait-status').dataset.status !== 'starting', null, { timeout: 10000 });
  r = await readouts(page);
  if (runRef.ok) assert(r.statusKey === 'running', `running from 0.975: ${r.status}`);
  else assert(r.statusKey === 'failed' && r.failure === runRef.failure, `running from 0.975: ${r.status} (${r.failure}) vs bslip step: ${runRef.failure}`);
  await shot(page, 'controls');
  await page._close();
});

test('play, pause, next event, next apex, reset and push work', async () => {
  const page = await open('');
  await fpReady(page);
  await page.waitForTimeout(500);
  await paused(page);
  const t0 = (await readouts(page)).time;
  await page.waitForTimeout(400);
  const t1 = (await readouts(page)).time;
  assert(t0 === t1 && t0 > 0, `paused clock moved: ${t0} → ${t1}`);
  // Each click goes to the next event (touchdown, takeoff or apex): the clock
  // advances every time, and within two events the phase changes.
  const before = await readouts(page);
  let last = before;
  const seen = [];
  for (let i = 0; i < 2; i++) {
    await page.click('#step-event');
    const now = await readouts(page);
    assert(now.time > last.time, `next event: ${last.stagePhase}@${last.time} → ${now.stagePhase}@${now.time}`);
    seen.push(now.stagePhase);
    last = now;
  }
  assert(seen.some((ph) => ph !== before.stagePhase), `two events from ${before.stagePhase}: ${seen}`);
  await page.click('#step-apex');
  const apex = await readouts(page);
  assert(apex.stagePhase === 'single support', `an apex of walking is in single support, not ${apex.stagePhase}`);
  await page.click('#reset');
  await page.waitForTimeout(100);
  const reset = await readouts(page);
  assert(reset.time === 0, `reset time ${reset.time}`);
  // A push of +1 cm at the next apex: from there the page's run is bslip
  // step's map iterated from (Δx*, y* + 0.01) (the push keeps Es): as many
  // good steps, then the same failure (or none).
  const fpA = cliStable(69, 14000, 816);
  const truth = cliSteps(69, 14000, 816, fpA.dx, fpA.y + 0.01, 30);
  await page.selectOption('#push-size', '0.01');
  await page.click('#push');
  await page.click('#play');
  await page.waitForFunction(() => /pushed/.test(document.getElementById('live').textContent), null, { timeout: 5000 });
  let r;
  if (truth.failure) {
    await page.waitForFunction(() => document.getElementById('gait-status').dataset.status === 'failed', null, { timeout: 20000 });
    r = await readouts(page);
    assert(r.failure === truth.failure && r.status.includes(`after ${truth.steps} steps`), `after the push: ${r.status} (${r.failure}); bslip step: ${truth.steps} steps, then ${truth.failure}`);
  } else {
    await page.waitForTimeout(4000);
    r = await readouts(page);
    assert(r.statusKey === 'walking', `after the push: ${r.status}; bslip step keeps walking`);
  }
  report.afterPush = r.status;
  await shot(page, 'after-push');
  await page._close();
});

test('keyboard-only use: tab order, focus ring, Space, arrows, shortcuts', async () => {
  const page = await open('');
  await fpReady(page);
  const seen = [];
  for (let i = 0; i < 40; i++) {
    await page.keyboard.press('Tab');
    const info = await page.evaluate(() => {
      const a = document.activeElement;
      const st = getComputedStyle(a);
      return { id: a.id || a.dataset.preset || a.tagName, outline: st.outlineStyle, width: st.outlineWidth };
    });
    seen.push(info.id);
    if (info.id === 'alpha') {
      assert(info.outline !== 'none' && info.width !== '0px', `visible focus on the slider: ${info.outline} ${info.width}`);
    }
  }
  for (const id of ['A', 'share', 'alpha', 'k', 'energy', 'play', 'reset', 'push']) {
    assert(seen.includes(id), `Tab reaches #${id} (seen ${seen.join(',')})`);
  }
  await page.focus('#alpha');
  const playing = await page.getAttribute('#play', 'aria-pressed');
  await page.keyboard.press('Space');
  await page.waitForTimeout(100);
  assert((await page.getAttribute('#play', 'aria-pressed')) !== playing, 'Space toggles play on a slider');
  await page.keyboard.press('ArrowLeft');
  assert(parseFloat(await page.inputValue('#alpha')) === 68.95, 'arrow keys move the slider');
  await page.keyboard.press('?');
  assert(!(await page.locator('#help').isHidden()), '? opens the help');
  // Every control has an accessible name.
  const unnamed = await page.evaluate(() => [...document.querySelectorAll('input,select,button')].filter((e) => {
    const byLabel = e.id && document.querySelector(`label[for="${e.id}"]`);
    return !(e.getAttribute('aria-label') || byLabel || e.closest('label') || e.textContent.trim());
  }).map((e) => e.id || e.outerHTML.slice(0, 60)));
  assert(unnamed.length === 0, `controls without a name: ${unnamed}`);
  await shot(page, 'keyboard');
  await page._close();
});

test('a share link and an embed URL reproduce the state', async () => {
  const page = await open('');
  await fpReady(page);
  await page.fill('#alpha-num', '71');
  await page.press('#alpha-num', 'Enter');
  await page.click('[data-preset="A"]');
  await page.fill('#alpha-num', '71');
  await page.press('#alpha-num', 'Enter');
  const r1 = await fpReady(page);
  await page.click('#share');
  const link = await page.inputValue('#share-text');
  assert(link.includes('alpha=71') && link.includes('k=14000') && link.includes('energy=816'), link);
  const copy = await open(new URL(link).search);
  const r2 = await fpReady(copy);
  assert(parseFloat(r2.alpha) === 71 && r2.fp === r1.fp, `shared: ${r2.alpha} ${r2.fp} vs ${r1.fp}`);
  await copy._close();
  await page.click('#embed');
  const snippet = await page.inputValue('#share-text');
  assert(/^<iframe src="[^"]+embed=1[^"]*"/.test(snippet), snippet);
  const src = /src="([^"]+)"/.exec(snippet)[1].replaceAll('&amp;', '&');
  const emb = await open(new URL(src).search);
  const r3 = await fpReady(emb);
  assert(r3.fp === r1.fp, `embed state ${r3.fp}`);
  assert(await emb.locator('header.bar').isHidden(), 'embed hides the header');
  assert(await emb.locator('#stage').isVisible(), 'embed shows the stage');
  await shot(emb, 'embed');
  await emb._close();
  await page._close();
});

test('malformed and hostile query strings leave the page working with a notice', async () => {
  const queries = [
    '?alpha=%3Cscript%3Ealert(1)%3C/script%3E',
    '?k=1e400&energy=-5',
    '?speed=abc&autoplay=maybe',
    '?panels=%3Cimg%20src=x%20onerror=alert(1)%3E',
    '?alpha=120&k=0&energy=99999',
    '?preset=%22%3E%3Csvg%20onload=alert(1)%3E',
    '?%00=%00&alpha=' + 'x'.repeat(5000),
    '?theme=%3Cb%3E&start=nope&gait=flying&y=1e9',
  ];
  for (const q of queries) {
    const page = await open(q);
    const r = await fpReady(page);
    assert(!r.noticeHidden && r.notice.length > 0, `${q}: a notice is shown`);
    const items = await page.evaluate(() => [...document.getElementById('notice-list').children].map((c) => [c.tagName, c.innerHTML]));
    assert(items.length > 0 && items.every(([tag, html]) => tag === 'LI' && !html.includes('<')), `${q}: notices are plain text: ${JSON.stringify(items)}`);
    const injected = await page.evaluate(() => document.querySelectorAll('img[src=x], svg[onload]').length + [...document.scripts].filter((s) => /alert/.test(s.textContent)).length);
    assert(injected === 0, `${q}: injected elements`);
    assert(['walking', 'running', 'starting', 'failed', 'none'].includes(r.statusKey), `${q}: status ${r.status}`);
    await page._close();
  }
});

test('hostile numbers in a link: compact notices, every clamp listed, nothing wider than a phone', async () => {
  const phone = { width: 390, height: 844 };
  const page = await open('?energy=1e308', { viewport: phone });
  let r = await fpReady(page);
  assert(r.notices.includes('energy = 1e308 is outside 500–3000 J: using 3000'), `compact notice: ${r.notices}`);
  assert(!/\d{10}/.test(r.notice), `no long digit runs: ${r.notice}`);
  assert(r.energy === '3000', `energy clamped: ${r.energy}`);
  const widths = await page.evaluate(() => ({ page: document.documentElement.scrollWidth, view: window.innerWidth, notice: document.getElementById('notice').getBoundingClientRect().right }));
  assert(widths.page <= widths.view + 1 && widths.notice <= widths.view, `page ${widths.page} px, notice to ${widths.notice} px on a ${widths.view} px phone`);
  await shot(page, 'hostile-energy-phone');
  await page._close();
  // Three clamps in one link: one notice bar lists all three (and the start
  // they make impossible, once).
  const page2 = await open('?alpha=1e309&k=1e-400&energy=-0');
  r = await fpReady(page2);
  const want = [
    /^alpha = ∞ is outside 45–89 deg: using 89$/,
    /^k = 0 is outside 2000–60000 N\/m: using 2000$/,
    /^energy = 0 is outside 500–3000 J: using 500$/,
  ];
  for (const w of want) assert(r.notices.filter((n) => w.test(n)).length === 1, `${w} once in: ${JSON.stringify(r.notices)}`);
  assert(r.notices.filter((n) => /cannot start/.test(n)).length === 1, `cannot start once: ${JSON.stringify(r.notices)}`);
  assert(r.alpha === '89' && r.k === '2' && r.energy === '500', `clamped inputs: ${r.alpha} ${r.k} ${r.energy}`);
  // Dismiss empties and hides the bar.
  await page2.click('#notice-close');
  r = await readouts(page2);
  assert(r.noticeHidden && r.notices.length === 0, `dismissed: ${r.notices}`);
  await page2._close();
});

test('"cannot start" is said once, however often the start is retried', async () => {
  for (const q of ['?alpha=89', '?alpha=89&start=apex']) {
    const page = await open(q);
    let r = await fpReady(page);
    const once = (r) => r.notices.filter((n) => /cannot start/.test(n)).length === 1;
    assert(once(r) && /touchdown height/.test(r.notice), `${q}: ${JSON.stringify(r.notices)}`);
    assert(r.statusKey === 'none' && !r.playing, `${q}: no valid start, Play not pressed: ${r.status} ${r.playing}`);
    for (const id of ['#reset', '#play', '#play', '#reset']) await page.click(id);
    r = await readouts(page);
    assert(once(r), `${q} after retries: ${JSON.stringify(r.notices)}`);
    assert(!r.playing, `${q}: Play does not show pressed without a valid run`);
    await page._close();
  }
});

test('a preset plays after any history, with the same outcome every time', async () => {
  const page = await open('');
  await fpReady(page);
  const status = () => page.evaluate(() => document.getElementById('gait-status').dataset);
  // Play's state after the next frame (it is drawn there).
  const pressed = async () => {
    await frames(page, 2);
    return (await page.getAttribute('#play', 'aria-pressed')) === 'true';
  };
  const setNumber = async (id, v) => {
    await page.fill(id, v);
    await page.press(id, 'Enter');
  };
  // The readouts change on the next frame: wait for it, so that no check
  // sees the state from before the click.
  const preset = async (name) => {
    await page.click(`[data-preset="${name}"]`);
    await frames(page, 2);
  };
  const walkingAndPlaying = () => page.waitForFunction(() => document.getElementById('gait-status').dataset.status === 'walking'
    && document.getElementById('play').getAttribute('aria-pressed') === 'true', null, { timeout: 10000 });
  // Each history (each starts with a preset, which plays) ends in a
  // different state of the run and of Play.
  const histories = {
    'took off': async () => {
      await preset('A');
      await page.click('input[name=start][value=apex]');
      await page.selectOption('#gait', 'walking');
      await setNumber('#apex-y-num', '0.999');
      await page.waitForFunction(() => document.getElementById('gait-status').dataset.failure === 'took_off', null, { timeout: 10000 });
      // The run goes on in flight until the body lands; then Play is released.
      await page.waitForFunction(() => document.getElementById('play').getAttribute('aria-pressed') === 'false', null, { timeout: 15000 });
    },
    'turned back': async () => {
      await preset('A');
      await page.click('input[name=start][value=apex]');
      await page.selectOption('#gait', 'running');
      await setNumber('#apex-y-num', '0.975');
      await page.waitForFunction(() => document.getElementById('gait-status').dataset.failure === 'turned_back', null, { timeout: 10000 });
      await page.waitForFunction(() => document.getElementById('play').getAttribute('aria-pressed') === 'false', null, { timeout: 5000 });
    },
    live: async () => {
      await preset('A');
      await walkingAndPlaying();
    },
    paused: async () => {
      await preset('A');
      await walkingAndPlaying();
      await page.click('#play');
      assert(!(await pressed()), 'paused');
    },
    'no valid start': async () => {
      await preset('A');
      await page.click('input[name=start][value=apex]');
      await page.selectOption('#gait', 'walking');
      await setNumber('#alpha-num', '89');
      await page.waitForFunction(() => document.getElementById('gait-status').dataset.status === 'none', null, { timeout: 10000 });
      await page.click('#play');
      assert(!(await pressed()), 'Play is not pressed without a valid run');
    },
  };
  const outcomes = [];
  for (let round = 0; round < 2; round++) {
    for (const [name, history] of Object.entries(histories)) {
      await history();
      const before = await status();
      await preset('B');
      // B starts from its stable fixed point and plays: walking, Play pressed, the clock running.
      await page.waitForFunction(() => {
        const st = document.getElementById('gait-status').dataset.status;
        const t = parseFloat(document.getElementById('stage').dataset.time);
        return st === 'walking' && t > 1 && document.getElementById('play').getAttribute('aria-pressed') === 'true';
      }, null, { timeout: 15000 }).catch(async () => {
        const r = await readouts(page);
        throw new Error(`preset B after "${name}" (${JSON.stringify(before)}): ${r.status}, t = ${r.time}, Play pressed ${r.playing}`);
      });
      const r = await readouts(page);
      outcomes.push({ name, fp: r.fp, statusKey: r.statusKey, stability: r.stability, alpha: r.alpha });
    }
  }
  const ref = JSON.stringify({ ...outcomes[0], name: '' });
  for (const o of outcomes) assert(JSON.stringify({ ...o, name: '' }) === ref, `after ${o.name}: ${JSON.stringify(o)} vs ${ref}`);
  assert(outcomes[0].alpha === '73' && outcomes[0].stability === 'stable', `B: ${ref}`);
  report.presetAfterHistories = outcomes.length;
  await page._close();
});

/** Counts the page's Worker constructions and terminations (an init script). */
function countWorkers() {
  const W = window.Worker;
  const n = { created: 0, terminated: 0 };
  window.bslipWorkerCount = n;
  window.Worker = class extends W {
    constructor(...args) {
      super(...args);
      n.created++;
    }
    terminate() {
      n.terminated++;
      super.terminate();
    }
  };
}

test('the wasm is fetched once and each worker is started once', async () => {
  const before = server.requests.length;
  const page = await open('', { init: countWorkers });
  await fpReady(page);
  await page.waitForFunction(() => window.bslipPerf && window.bslipPerf.mapCoarseMs > 0, null, { timeout: 30000 });
  const wasm = server.requests.slice(before).filter((p) => p.endsWith('.wasm'));
  const count = await page.evaluate(() => window.bslipWorkerCount);
  report.wasmFetches = wasm.length;
  report.workers = count;
  // One fixed-point worker, one for the branches panel and the map's
  // pool (hardwareConcurrency − 1, 2 to 8), none replaced; they get the
  // page's compiled module, so the wasm travels once.
  const pool = await page.evaluate(() => Math.min(8, Math.max(2, (navigator.hardwareConcurrency || 2) - 1)));
  assert(count.created === 2 + pool && count.terminated === 0, `workers: ${JSON.stringify(count)} (pool ${pool})`);
  assert(wasm.length === 1, `wasm fetches: ${wasm.length} (${wasm})`);
  await page._close();
});

test('a failing worker is reported as a notice and the page carries on', async () => {
  // The fixed-point worker cannot load: the page says so and computes on the main thread.
  const fault = 'injected fault';
  const page = await open('', {
    init: [(f) => { window.bslipTestWorkerScript = { 'fixed-points': `throw new Error(${JSON.stringify(f)})` }; }, fault],
    allowErrors: /injected fault/,
  });
  let r = await fpReady(page);
  assert(r.stable === 'true' && r.stability === 'stable', `fixed point without its worker: ${r.fp}`);
  assert(r.notices.some((n) => /fixed-point worker failed/.test(n) && n.includes(fault) && /main thread/.test(n)), `notice: ${JSON.stringify(r.notices)}`);
  await page._close();
  // A map worker that says it is ready (a packed Response::Ready, tag 11:
  // web::state::protocol) and crashes on its first line: its line goes to the other
  // worker, the coarse map completes, and the notice says so.
  const crash = 'let n = 0; self.onmessage = () => { if (++n > 1) throw new Error("injected crash"); }; self.postMessage(new Float64Array([11]));';
  const page2 = await open('', { init: [(c) => { window.bslipTestWorkerScript = { 'map-2': c }; }, crash], allowErrors: /injected crash/ });
  // Its replacements crash too (the hook's script is every map-2's): after
  // the last one the map goes on with the other worker.
  await page2.waitForFunction(() => /the map goes on with 1 worker/.test(document.getElementById('notice-list').textContent), null, { timeout: 20000 });
  r = await readouts(page2);
  assert(r.notices.some((n) => /^map worker 2 failed \(.*injected crash.*\): a new worker takes its place$/.test(n)), `notice: ${JSON.stringify(r.notices)}`);
  assert(r.notices.some((n) => /^map worker 2 failed \(.*injected crash.*\): the map goes on with 1 worker$/.test(n)), `notice: ${JSON.stringify(r.notices)}`);
  await page2.waitForFunction(() => window.bslipPerf && window.bslipPerf.mapCoarseMs > 0, null, { timeout: 30000 });
  await page2._close();
  // Both map workers fail to load: the map cannot be computed, and says so.
  const page3 = await open('', {
    init: () => { window.bslipTestWorkerScript = { 'map-1': 'throw new Error("injected map fault")', 'map-2': 'throw new Error("injected map fault")' }; },
    allowErrors: /injected map fault/,
  });
  await page3.waitForFunction(() => /the map cannot be computed/.test(document.getElementById('notice-list').textContent), null, { timeout: 20000 });
  r = await fpReady(page3);
  assert(r.stable === 'true', 'the fixed point does not need the map workers');
  await page3._close();
});

test('works from a sub-path and exports CSV and PNG', async () => {
  const page = await open('', { base: '/course/lab/' });
  const r = await fpReady(page);
  assert(r.stable === 'true', `sub-path: ${r.fp}`);
  assert(r.noticeHidden, `no worker fallback notice: ${r.notice}`);
  await page.waitForTimeout(1500);
  const [csv] = await Promise.all([page.waitForEvent('download'), page.click('#export-csv')]);
  const text = readFileSync(await csv.path(), 'utf8');
  assert(text.startsWith('time_s,x_m,y_m,'), text.slice(0, 80));
  assert(text.trim().split('\n').length > 50, 'CSV has the plotted samples');
  const [png] = await Promise.all([page.waitForEvent('download'), page.click('#export-png')]);
  const bytes = readFileSync(await png.path());
  assert(bytes.subarray(1, 4).toString() === 'PNG', 'PNG signature');
  writeFileSync(join(ART, 'export.png'), bytes);
  await page._close();
});

test('the built folder works opened from disk', async () => {
  const page = await open('', { file: true });
  const r = await fpReady(page);
  const ref = cliStable(69, 14000, 816);
  assert(r.stable === 'true', `from disk: ${r.fp}`);
  near(parseFp(r.fp).y, ref.y, 6e-5, 'y* from disk');
  // The workers start from blob: URLs there too (offline.test.mjs goes further): no notice.
  const by = await page.evaluate(() => document.getElementById('fp').dataset.computedBy);
  assert(by === 'worker', `from disk the fixed point comes from the worker: ${by}`);
  await page.waitForFunction(() => window.bslipPerf && window.bslipPerf.mapCoarseMs > 0, null, { timeout: 30000 });
  const notices = (await readouts(page)).notices;
  assert(notices.length === 0, `from disk: ${JSON.stringify(notices)}`);
  await page.waitForFunction(() => document.getElementById('gait-status').dataset.status === 'walking', null, { timeout: 10000 });
  await shot(page, 'from-disk');
  await page._close();
}, { engines: ALL });

test('projector theme and narrow phone screens', async () => {
  const page = await open('?theme=projector');
  await fpReady(page);
  const bg = await page.evaluate(() => getComputedStyle(document.body).backgroundColor);
  assert(bg === 'rgb(0, 0, 0)', `projector background ${bg}`);
  await shot(page, 'projector');
  await page.setViewportSize({ width: 390, height: 844 });
  await page.waitForTimeout(300);
  const overflow = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
  assert(overflow <= 1, `no horizontal scrolling on a phone (${overflow}px)`);
  const box = await page.locator('#play').boundingBox();
  assert(box.height >= 44, `touch target ${box.height}px`);
  await shot(page, 'phone');
  await page._close();
});

test('frame time, first frame and transfer size', async () => {
  const page = await open('');
  await fpReady(page);
  await page.waitForTimeout(8000); // ~480 frames into the window of 600
  const perf = await page.evaluate(() => window.bslipPerf);
  report.frame = perf;
  // The bars (work ≤ 8 ms, interval ≤ 17 ms, first frame ≤ 1 s) are reported,
  // not asserted: timings depend on the machine (and headless Firefox and
  // WebKit under Xvfb draw in software). This only checks the loop runs.
  assert(perf.frames > 60 && perf.workMedianMs > 0, `frame loop: ${JSON.stringify(perf)}`);
  // Worker timing for repeated analyses (slider drag): median of 15.
  const times = [];
  for (let i = 0; i < 15; i++) {
    await page.focus('#alpha');
    await page.keyboard.press(i % 2 ? 'ArrowLeft' : 'ArrowRight');
    await fpReady(page);
    await page.waitForTimeout(50);
    times.push(await page.evaluate(() => window.bslipPerf.workerMs));
  }
  times.sort((a, b) => a - b);
  report.workerMedianMs = times[7];
  await page._close();
  // Transfer size: every file a fresh load fetches over HTTP, gzipped.
  const before = server.requests.length;
  const fresh = await open('');
  await fpReady(fresh);
  await fresh._close();
  const fetched = [...new Set(server.requests.slice(before).map((p) => p.replace(/^\//, '')))];
  let total = 0;
  const files = {};
  for (const f of fetched) {
    const body = readFileSync(join(DIST, f === '' ? 'index.html' : f));
    const gz = gzipSync(body, { level: 9 }).length;
    files[f || 'index.html'] = gz;
    if (/\.(wasm|js)$/.test(f)) total += gz;
  }
  assert(!fetched.some((f) => f.includes('offline')), 'the offline bundle is not fetched over HTTP');
  report.gzip = files;
  report.wasmJsGzipKB = +(total / 1024).toFixed(1);
  report.wasmJsGzipBytes = total;
  report.barsMet = {
    workMedianMs: report.frame.workMedianMs <= 8,
    intervalMedianMs: report.frame.intervalMedianMs <= 17,
    firstFrameMs: report.frame.firstFrameMs <= 1000,
    // The 250 kB, in bytes (250 KiB would be 256,000).
    wasmJsGzip: total <= 250000,
  };
}, { engines: ALL });

test('paused, the stage and the live plots are not redrawn; a step, the theme and playing redraw them', async () => {
  // Counts the redraws of the stage and the plots (each starts with one
  // fillRect of the background).
  const count = () => {
    window.bslipTestDraws = { stage: 0, plots: 0 };
    const fill = CanvasRenderingContext2D.prototype.fillRect;
    CanvasRenderingContext2D.prototype.fillRect = function (...a) {
      if (this.canvas.id in window.bslipTestDraws) window.bslipTestDraws[this.canvas.id] += 1;
      return fill.apply(this, a);
    };
  };
  const page = await open('?preset=A&panels=controls,readouts,stage,plots', { init: count });
  await fpReady(page);
  const all = () => page.evaluate(() => ({ ...window.bslipTestDraws }));
  const draws = async () => (await all()).plots;
  const over = async (n) => { const d0 = await draws(); await frames(page, n); return (await draws()) - d0; };
  const stageOver = async (n) => { const d0 = (await all()).stage; await frames(page, n); return (await all()).stage - d0; };
  assert(await over(20) >= 15, 'playing: the plots are redrawn every frame');
  assert(await stageOver(20) >= 15, 'playing: the stage is redrawn every frame');
  await paused(page);
  await frames(page, 3);
  assert(await over(30) === 0, 'paused: no redraw of the plots');
  // The camera settles on the walker within a few dozen frames.
  await frames(page, 60);
  assert(await stageOver(30) === 0, 'paused: no redraw of the stage once the camera settled');

  const before = await page.screenshot({ clip: await page.locator('#plots').boundingBox() });
  const stageBefore = (await all()).stage;
  await page.click('#step-event');
  await frames(page, 3);
  assert((await all()).stage > stageBefore, 'a step while paused redraws the stage');
  assert(await over(20) === 0, 'paused after a step: no more redraws');
  const after = await page.screenshot({ clip: await page.locator('#plots').boundingBox() });
  assert(!before.equals(after), 'a step while paused redraws the plots');
  const d0 = await draws();
  // (The projector theme also resizes the canvas, which alone redraws it.)
  await page.click('#theme');
  await frames(page, 10);
  const themed = (await draws()) - d0;
  assert(themed >= 1 && themed <= 2, `the projector theme redraws the paused plots (${themed})`);
  await page.click('#play');
  await frames(page, 2);
  assert(await over(20) >= 15, 'playing again: the plots redrawn every frame');
  assert(await stageOver(20) >= 15, 'playing again: the stage redrawn every frame');
  await page._close();
});

test('a hidden map computes nothing; shown, it fills; hidden again, it pauses, and goes on when shown', async () => {
  // The embed view and panels= without the map: the workers compute no map.
  const page = await open('?preset=A&panels=controls,readouts,stage,plots');
  await fpReady(page);
  await page.waitForTimeout(2000);
  await frames(page, 40);
  const hidden = await page.evaluate(() => window.bslipPerf);
  assert(hidden.mapCells === 0 && hidden.mapBusyMs === 0 && !(hidden.mapCoarseMs > 0), `hidden map: ${hidden.mapCells} cells, busy ${hidden.mapBusyMs} ms`);
  const panels = (list) => page.evaluate((list) => window.postMessage({ type: 'bslip:panels', list }, location.origin), list);
  // Shown: it fills.
  await panels('controls,readouts,stage,plots,map');
  await page.waitForFunction(() => window.bslipPerf.mapCoarseMs > 0, null, { timeout: 20000 });
  // Hidden mid-fill: the lines in flight finish, then the cells stop.
  await panels('controls,readouts,stage,plots');
  await page.waitForTimeout(1500);
  await frames(page, 40);
  const paused1 = await page.evaluate(() => window.bslipPerf);
  await page.waitForTimeout(1500);
  await frames(page, 40);
  const paused2 = await page.evaluate(() => window.bslipPerf);
  assert(!(paused2.mapFullMs > 0) && paused2.mapCells === paused1.mapCells && paused2.mapBusyMs === paused1.mapBusyMs,
    `paused map: ${paused1.mapCells} then ${paused2.mapCells} cells, full ${paused2.mapFullMs}`);
  // Shown again: it goes on from there to full resolution.
  await panels('controls,readouts,stage,plots,map');
  await page.waitForFunction(() => window.bslipPerf.mapFullMs > 0, null, { timeout: 120000 });
  const done = await page.evaluate(() => window.bslipPerf);
  assert(done.mapCells > paused2.mapCells && done.mapHeldMs >= 3000, `resumed map: ${done.mapCells} cells, held ${done.mapHeldMs} ms`);
  report.hiddenMap = { pausedAtCells: paused2.mapCells, cells: done.mapCells, fullMs: done.mapFullMs, heldMs: done.mapHeldMs };
  await page._close();
});

test('the map fills coarse to fine off the main thread; hover, click and keys move the sliders', async () => {
  const page = await open('?preset=A');
  await fpReady(page);
  await page.waitForFunction(() => window.bslipPerf && window.bslipPerf.mapCoarseMs > 0, null, { timeout: 20000 });
  const during = await page.evaluate(() => window.bslipPerf);
  await page.waitForFunction(() => window.bslipPerf.mapFullMs > 0, null, { timeout: 120000 });
  const done = await page.evaluate(() => window.bslipPerf);
  report.map = { coarseMs: done.mapCoarseMs, fullMs: done.mapFullMs, intervalMedianMsWhileScanning: done.intervalMedianMs, workMedianMsWhileScanning: done.workMedianMs, atCoarse: during.intervalMedianMs };
  // The frame loop kept running while the workers computed.
  assert(done.frames > 120, `frames while scanning: ${done.frames}`);
  await scrollTo(page, '#map');
  const mapBox = await box(page, '#map');
  // Hover a few points: each describes a computed cell.
  const info = async (fx, fy) => {
    await page.mouse.move(mapBox.x + fx * mapBox.width, mapBox.y + fy * mapBox.height);
    await frames(page);
    return await page.textContent('#map-info');
  };
  let text = '';
  for (const [fx, fy] of [[0.3, 0.75], [0.45, 0.7], [0.2, 0.8]]) {
    text = await info(fx, fy);
    assert(/α0 = [0-9.]+°, k = [0-9.]+ kN\/m: /.test(text) && !/not computed/.test(text), `hover: ${text}`);
  }
  // The hovered cell's class is the single-point analysis of the core.
  const [, a, k] = /α0 = ([0-9.]+)°, k = ([0-9.]+) kN/.exec(text);
  const ref = cliStable(+a, Math.round(+k * 1000), 816);
  if (ref) {
    assert(text.includes(`walking, ${ref.peaks} peak`) && text.includes(ref.symmetric ? 'symmetric' : 'asymmetric'), `map ${text} vs CLI ${JSON.stringify(ref)}`);
  } else {
    assert(/none|no stable/.test(text), `map ${text} vs CLI: no stable point`);
  }
  // A click moves the sliders to the cell.
  await page.mouse.click(mapBox.x + 0.2 * mapBox.width, mapBox.y + 0.8 * mapBox.height);
  await frames(page);
  const clicked = await page.textContent('#map-info');
  const [, ca, ck] = /α0 = ([0-9.]+)°, k = ([0-9.]+) kN/.exec(clicked);
  const r = await fpReady(page);
  near(parseFloat(r.alpha), +ca, 1e-9, 'α0 after the click');
  near(parseFloat(r.k), +ck, 1e-9, 'k after the click');
  // Keyboard: arrows move the map cursor, Enter applies.
  await page.focus('#map');
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('Enter');
  const r2 = await fpReady(page);
  near(parseFloat(r2.alpha), +ca + 0.25, 1e-9, 'α0 after → Enter');
  await shot(page, 'map');
  // Changing Es restarts the scan.
  await page.fill('#energy-num', '800');
  await page.press('#energy-num', 'Enter');
  await page.waitForFunction(() => !(window.bslipPerf.mapFullMs > 0), null, { timeout: 5000 });
  await page.waitForFunction(() => window.bslipPerf.mapCoarseMs > 0, null, { timeout: 20000 });
  await page._close();
}, { engines: ALL });

// Near B's Neimark–Sacker curve (816 J, 6.75 kN/m) the search's 50 seeds
// find the stable gait at 67.25° and miss it at 67.75°. Moved there, the
// page starts Newton from the gait it had (the readouts say so), and shows
// what `bslip fixed-points --dx --y` finds from the same start; loaded
// there afresh it has no start, and says what the search alone finds.
test('readouts: where the search misses the stable gait, Newton from the gait before finds it, as bslip fixed-points --dx --y', async () => {
  const before = cliStable(67.25, 6750, 816);
  const fresh = await open('?alpha=67.75&k=6750&energy=816');
  const r0 = await fpReady(fresh);
  const plain = cli(['fixed-points', '--alpha', '67.75', '--k', '6750', '--energy', '816', '--json']);
  assert(!plain.fixed_points.some((f) => f.stable) && r0.stable === 'false', `fresh at 67.75°: ${r0.fp} (${r0.stable})`);
  await fresh._close();
  const page = await open('?alpha=67.25&k=6750&energy=816');
  const r1 = await fpReady(page);
  assert(r1.stable === 'true' && Math.abs(parseFp(r1.fp).y - before.y) < 6e-5, `67.25°: ${r1.fp} against ${before.y}`);
  await page.evaluate(() => {
    const e = document.getElementById('alpha');
    e.value = '67.75';
    e.dispatchEvent(new Event('input', { bubbles: true }));
  });
  await page.waitForFunction(() => document.getElementById('alpha').value === '67.75');
  const r2 = await fpReady(page);
  const ref = cli(['fixed-points', '--alpha', '67.75', '--k', '6750', '--energy', '816', '--dx', `${before.dx}`, '--y', `${before.y}`, '--json']);
  const stable = ref.fixed_points.find((f) => f.stable);
  assert(stable && stable.found_by === 'newton_from_guess', `the CLI from the same start: ${JSON.stringify(ref.fixed_points.map((f) => [f.y, f.stable, f.found_by]))}`);
  const shown = parseFp(r2.fp);
  assert(r2.stable === 'true' && Math.abs(shown.y - stable.y) < 6e-5 && Math.abs(shown.dx - stable.dx) < 6e-5, `67.75° after 67.25°: ${r2.fp} against ${stable.dx}, ${stable.y}`);
  assert(r2.note.includes('Found by Newton from the gait of the parameters before'), `the note says how: ${r2.note}`);
  // The return map's basin has that gait as its attractor (its job
  // carries the start), as the readouts show it.
  await page.waitForFunction(() => document.getElementById('returnmap').dataset.attractors !== '' && document.getElementById('returnmap').dataset.computed > 0, null, { timeout: 60000 });
  const attractors = await page.evaluate(() => document.getElementById('returnmap').dataset.attractors);
  // (The same fixed point, by Newton from another start: to 1e-9.)
  const at = attractors.split(';').map((a) => a.split(',').map(Number));
  assert(at.length === 1 && Math.abs(at[0][0] - stable.dx) < 1e-9 && Math.abs(at[0][1] - stable.y) < 1e-9, `the basin's attractors ${attractors} against ${stable.dx},${stable.y}`);
  await page._close();
});
