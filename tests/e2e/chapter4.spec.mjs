// Chapter 4 calculators (courses of stopping, springs): deep links for every resistance, switching
// the case, plots and the probe time (typed and dragged), invalid input, design questions, presets,
// the comparison of force courses, springs in series/parallel and the limited-stroke pair.
// Reference values: closed forms below and /work/shared/book/errata.md A1, A2, A8; tolerance 1e-6.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { harness, assertClose, waitUntil } from './harness.mjs';

const h = harness();
const REL = 1e-6;

const V10 = 10 / 3.6; // 10 km/h in m/s
const PLOTS = ['x-t', 'v-t', 'a-t', 'F-t', 'F-x', 'v-x', 'energy'];
const CASE_FIELDS = { F_t: ['constant-force', 'spring-friction'], b: ['spring-viscous'], R: ['spring-quadratic'] };
const BASE = 'm=1000&v0=10km/h&k=500N/mm'; // the bumper of Sec. 2.7 / 4.2

// ---- closed forms (SI) ----
const spring = (m, v0, k) => {
  const w = Math.sqrt(k / m);
  const F_max = v0 * Math.sqrt(m * k);
  return {
    omega: w, t_b: Math.PI / (2 * w), x_b: v0 / w, F_max, a_max: F_max / m, E_kin: 0.5 * m * v0 * v0, CFE: 0.5,
    x: (t) => (v0 / w) * Math.sin(w * t),
  };
};
const constantForce = (m, v0, F_t) => ({
  t_b: (m * v0) / F_t, x_b: (m * v0 * v0) / (2 * F_t), F_max: F_t, a_max: F_t / m, E_kin: 0.5 * m * v0 * v0, CFE: 1,
});
const viscous = (m, v0, k, b) => {
  const w = Math.sqrt(k / m);
  const N = b / (2 * m);
  let t_b, x;
  if (N < w) {
    const wd = Math.sqrt(w * w - N * N);
    t_b = Math.atan2(wd, N) / wd;
    x = (t) => (v0 / wd) * Math.exp(-N * t) * Math.sin(wd * t);
  } else if (N === w) {
    t_b = 1 / N;
    x = (t) => v0 * t * Math.exp(-N * t);
  } else {
    const al = Math.sqrt(N * N - w * w);
    t_b = Math.atanh(al / N) / al;
    x = (t) => (v0 / al) * Math.exp(-N * t) * Math.sinh(al * t);
  }
  return { omega: w, N, zeta: N / w, t_b, x_b: x(t_b), x, F_damper_initial: b * v0 };
};

async function expectSi(expected, rel = REL) {
  for (const [id, v] of Object.entries(expected)) {
    const got = await h.waitSi(id);
    assertClose(got, v, rel, `[data-out="${id}"] data-si`, 1e-12);
  }
}

/** The result row of [data-out=id] is shown (not in a hidden row) and has a finite data-si. */
async function shownResult(id) {
  return h.page.evaluate((id) => {
    const e = document.querySelector(`[data-out="${CSS.escape(id)}"]`);
    return !!e && !e.closest('[hidden]') && (e.hasAttribute('data-si') || e.hasAttribute('data-value'));
  }, id);
}

async function expectAllPlotsDrawn(ids = PLOTS, what = '') {
  assert.deepEqual((await h.plots()).sort(), [...ids].sort(), `${what} plots`);
  for (const p of ids) {
    const s = await h.canvasStats(p);
    assert.ok(s.width > 0 && s.height > 0 && s.nonBackground >= 50, `${what} plot ${p} is drawn (non-blank): ${JSON.stringify(s)}`);
  }
}

async function noNaN() {
  assert.deepEqual(await h.findNaN(), [], 'no NaN/undefined/Infinity on the page');
}

/** Input `id` is rejected: a role=alert message, no result has data-si or shows a number, no NaN. */
async function expectInvalid(id) {
  const msg = await waitUntil(() => h.errorText(id), (t) => t !== null, { message: `[role=alert][data-err="${id}"] message` });
  assert.ok(msg.length > 2, `readable message for ${id}: ${msg}`);
  const outs = await h.outputs();
  assert.deepEqual(Object.entries(outs).filter(([, si]) => si !== null), [], `no data-si on any result while ${id} is invalid`);
  for (const out of ['t_b', 'x_b', 'F_max', 'x_at']) {
    const text = ((await h.$out(out).textContent().catch(() => '')) ?? '').split(out).join('');
    assert.ok(!/\d/.test(text), `[data-out="${out}"] shows no number while ${id} is invalid: ${JSON.stringify(text)}`);
  }
  await noNaN();
}

const note = (key) => h.page.locator(`[data-note="${key}"]`);

// ------------------------------------------------------------------------------------------------
describe('stopping: every case by deep link', () => {
  test('spring: the bumper (m 1000 kg, v0 10 km/h, k 500 N/mm)', async () => {
    await h.openCalc('stopping', `case=spring&${BASE}`);
    const s = spring(1000, V10, 5e5);
    await expectSi({ x_b: 0.124226, t_b: 0.0702481, F_max: 62113 }, 1e-5); // the book's rounded numbers
    await expectSi({ t_b: s.t_b, x_b: s.x_b, F_max: s.F_max, a_max: s.a_max, E_kin: s.E_kin, CFE: 0.5, omega: s.omega });
    await expectSi({ x_at: s.x(0.03) }); // default probe t = 30 ms
    assert.equal(await h.readValue('rebounds'), 'true', 'a bare spring throws the body back');
    for (const id of ['x_b_book', 't_b_book', 'regime', 'omega_d']) assert.equal(await shownResult(id), false, `${id} not shown for a spring`);
    await expectAllPlotsDrawn(PLOTS, 'spring');
    await noNaN();
  });

  test('spring-friction: errata A1 (k 5e5 N/m, F_t 20 kN), the book value shown beside', async () => {
    await h.openCalc('stopping', 'case=spring-friction&m=1000&v0=10km/h&k=5e5&F_t=20kN');
    await expectSi({ t_b: 0.0563169749, x_b: 0.0905070832, x_b_book: 0.0842259987, t_b_book: 0.0702481473 });
    const x_b = 0.0905070832;
    await expectSi({ F_max: 5e5 * x_b + 2e4, E_kin: 0.5 * 1000 * V10 * V10 }, 1e-6);
    assertClose(await h.readSi('CFE'), (0.5 * 1000 * V10 * V10) / x_b / (5e5 * x_b + 2e4), REL, 'CFE');
    assert.equal(await h.readValue('rebounds'), 'true', 'k x_b = 45 kN > F_t: the body springs back');
    assert.equal(await note('stopping.note.book_friction').count(), 1, 'the errata A1 note is shown');
    assert.match(await note('stopping.note.book_friction').textContent(), /\d/, 'the note quotes the numbers');
    await expectAllPlotsDrawn(PLOTS, 'spring-friction');
    await noNaN();
  });

  test('spring-friction without friction (F_t = 0) is the spring case', async () => {
    await h.openCalc('stopping', `case=spring-friction&F_t=0&${BASE}`);
    assert.equal(await h.errorText('F_t'), null, 'F_t = 0 is accepted');
    const s = spring(1000, V10, 5e5);
    await expectSi({ t_b: s.t_b, x_b: s.x_b, F_max: s.F_max, x_at: s.x(0.03) });
    await expectAllPlotsDrawn(PLOTS, 'spring-friction (F_t = 0)');
    await noNaN();
    await h.setInput('F_t', '-1');
    assert.ok(await h.errorText('F_t'), 'a negative friction force is refused');
  });

  test('spring-friction that sticks (k x_b ≤ F_t): no rebound', async () => {
    await h.openCalc('stopping', 'case=spring-friction&m=1000&v0=10km/h&k=50N/mm&F_t=20kN');
    const k = 5e4, F = 2e4;
    const x_b = (Math.sqrt(F * F + k * 1000 * V10 * V10) - F) / k;
    await expectSi({ x_b, t_b: Math.atan((1000 * Math.sqrt(k / 1000) * V10) / F) / Math.sqrt(k / 1000) });
    assert.ok(k * x_b <= F, 'precondition: friction holds the spring');
    assert.equal(await h.readValue('rebounds'), 'false');
    assert.equal(await note('stopping.note.sticks').count(), 1, 'the "sticks" note');
    await expectAllPlotsDrawn(PLOTS, 'spring-friction (sticks)');
    await noNaN();
  });

  for (const [m, v0, k, R, x_b] of [
    [1, 5, 100, 2, 0.3840195235],
    [900, 4, 3e5, 0.01, 0.2189291835],
    [900, 4, 3e5, 1.5, 0.1981802848],
    [12, 9, 4000, 25, 0.1371649525],
  ]) {
    test(`spring-quadratic: errata A2 row m ${m}, v0 ${v0}, k ${k}, R ${R} → x_b ${x_b}`, async () => {
      await h.openCalc('stopping', `case=spring-quadratic&m=${m}&v0=${v0}&k=${k}&R=${R}`);
      // book (4.60): R v0²/(2ω²); the damper's force at first contact ½ m R v0²
      await expectSi({ x_b, x_b_book: (R * v0 * v0 * m) / (2 * k), F_damper_initial: 0.5 * m * R * v0 * v0, E_kin: 0.5 * m * v0 * v0 });
      const t_b = await h.waitSi('t_b');
      assert.ok(t_b > 0 && t_b < Math.PI / (2 * Math.sqrt(k / m)) * (1 + 1e-9), `0 < t_b ≤ π/(2ω) (damping shortens the stop): ${t_b}`);
      assert.equal(await note('stopping.note.book_quadratic').count(), 1, 'the errata A2 note');
      if (m === 1) await expectAllPlotsDrawn(PLOTS, 'spring-quadratic');
      await noNaN();
    });
  }

  test('constant-force: x_b = m v0²/(2 F_t), t_b = m v0/F_t, CFE 1', async () => {
    await h.openCalc('stopping', 'case=constant-force&m=1500&v0=36km/h&F_t=30kN');
    const c = constantForce(1500, 10, 3e4);
    await expectSi({ x_b: c.x_b, t_b: c.t_b, F_max: c.F_max, a_max: c.a_max, E_kin: c.E_kin, CFE: 1 });
    await expectSi({ x_at: 10 * 0.03 - (0.5 * 3e4 * 0.03 * 0.03) / 1500 });
    assert.equal(await h.readValue('rebounds'), 'false');
    assert.equal(await shownResult('omega'), false, 'no ω for a constant force');
    await expectAllPlotsDrawn(PLOTS, 'constant-force');
    await noNaN();
  });

  // m 1000 kg, k 400 N/mm: ω = 20 1/s, critical b = 2√(km) = 40 kN·s/m exactly.
  for (const [b, regime] of [
    [20000, 'under'],
    [40000, 'critical'],
    [80000, 'over'],
  ]) {
    test(`spring-viscous: b = ${b / 1000} kN·s/m is ${regime}`, async () => {
      await h.openCalc('stopping', `case=spring-viscous&m=1000&v0=10km/h&k=400N/mm&b=${b}`);
      const s = viscous(1000, V10, 4e5, b);
      assert.equal(await waitUntil(() => h.readValue('regime'), (v) => v !== null), regime);
      await expectSi({ t_b: s.t_b, x_b: s.x_b, N: s.N, zeta: s.zeta, omega: s.omega, F_damper_initial: s.F_damper_initial, x_at: s.x(0.03) });
      if (regime === 'under') await expectSi({ omega_d: Math.sqrt(s.omega ** 2 - s.N ** 2) });
      else assert.equal(await shownResult('omega_d'), false, `no ω₁ when ${regime}`);
      await expectAllPlotsDrawn(PLOTS, `spring-viscous ${regime}`);
      await noNaN();
    });
  }

  test('spring-viscous: b = 2·√(k m) typed for k 500 N/mm is critical', async () => {
    const b = 2 * Math.sqrt(5e5 * 1000);
    await h.openCalc('stopping', `case=spring-viscous&${BASE}&b=${b}`);
    assert.equal(await waitUntil(() => h.readValue('regime'), (v) => v !== null), 'critical');
    await expectSi({ t_b: (2 * 1000) / b, x_b: (V10 * 2 * 1000) / b / Math.E });
  });
});

describe('stopping: switching the case', () => {
  test('the select keeps m, v0, k as typed, shows/hides F_t, b, R and the results, updates the URL', async () => {
    await h.openCalc('stopping');
    await h.setInput('m', '1200 kg');
    await h.setInput('v0', '15 km/h');
    await h.setInput('k', '600 N/mm');
    const typed = { m: await h.value('m'), v0: await h.value('v0'), k: await h.value('k') };
    assert.match(typed.m, /1200/);
    const s = spring(1200, 15 / 3.6, 6e5);
    await expectSi({ x_b: s.x_b, t_b: s.t_b });
    const hist = await h.historyLength();

    for (const c of ['spring-friction', 'spring-viscous', 'spring-quadratic', 'constant-force', 'spring']) {
      await h.setInput('case', c);
      assert.equal(await h.value('case'), c);
      await waitUntil(() => h.query().get('case'), (v) => v === c || (c === 'spring' && v === null), { message: `URL case=${c}` });
      assert.equal(await h.value('m'), typed.m, `m kept when switching to ${c}`);
      assert.equal(await h.value('v0'), typed.v0, `v0 kept when switching to ${c}`);
      const q = h.query();
      assert.match(q.get('m') ?? '', /1200/, `m in the URL (${c})`);
      assert.match(q.get('v0') ?? '', /15/, `v0 in the URL (${c})`);
      const kVisible = c !== 'constant-force';
      assert.equal(await h.$in('k').isVisible(), kVisible, `k field ${kVisible ? 'shown' : 'hidden'} for ${c}`);
      if (kVisible) assert.equal(await h.value('k'), typed.k, `k kept when switching to ${c}`);
      for (const [f, cases] of Object.entries(CASE_FIELDS)) {
        assert.equal(await h.$in(f).isVisible(), cases.includes(c), `${f} field ${cases.includes(c) ? 'shown' : 'hidden'} for ${c}`);
      }
      await h.waitSi('x_b');
      const rows = {
        x_b_book: ['spring-friction', 'spring-quadratic'],
        t_b_book: ['spring-friction'],
        regime: ['spring-viscous'],
        F_damper_initial: ['spring-viscous', 'spring-quadratic'],
        omega: ['spring', 'spring-friction', 'spring-viscous', 'spring-quadratic'],
      };
      for (const [out, cases] of Object.entries(rows)) {
        assert.equal(await shownResult(out), cases.includes(c), `result ${out} ${cases.includes(c) ? 'shown' : 'hidden'} for ${c}`);
      }
      await noNaN();
    }
    // back on the spring with the very same inputs, the same results
    await expectSi({ x_b: s.x_b, t_b: s.t_b, F_max: s.F_max });
    assert.equal(await h.historyLength(), hist, 'editing the case replaces the history entry');
  });
});

/** A hash of every plot canvas's pixels: { plotId: hash }. */
const pixelHashes = () =>
  h.page.evaluate(() =>
    Object.fromEntries(
      [...document.querySelectorAll('canvas[data-plot]')].map((c) => {
        // A copy of what the canvas shows (a canvas that the plot worker draws has no context here).
        const copy = new OffscreenCanvas(c.width, c.height).getContext('2d');
        copy.drawImage(c, 0, 0);
        const data = copy.getImageData(0, 0, c.width, c.height).data;
        let hash = 0;
        for (const byte of data) hash = (Math.imul(hash, 31) + byte) | 0;
        return [c.dataset.plot, hash];
      }),
    ),
  );

describe('stopping: plots and the probe time', () => {
  test('typing t = 20 ms moves x_at and redraws every plot', async () => {
    await h.openCalc('stopping', `case=spring&${BASE}`);
    const s = spring(1000, V10, 5e5);
    await expectSi({ x_at: s.x(0.03) });
    for (const p of PLOTS) await h.canvasStats(p);
    const before = await h.drawCounts();
    await h.setInput('t', '20 ms');
    await waitUntil(() => h.readSi('x_at'), (v) => Math.abs(v - s.x(0.02)) <= REL * s.x(0.02), { message: 'x_at at 20 ms' });
    await h.waitRedrawn(PLOTS, before, 'redrawn for t = 20 ms');
    assert.match(h.query().get('t') ?? '', /20/, 't in the URL');
    assert.ok(await h.canvasDrawn('x-t'), 'x-t still drawn');
  });

  test('dragging on the x-t plot sets t and x_at', async () => {
    await h.openCalc('stopping', `case=spring&${BASE}`);
    const s = spring(1000, V10, 5e5);
    await expectSi({ x_at: s.x(0.03) });
    const canvas = h.page.locator('canvas[data-plot="x-t"]');
    await h.canvasStats('x-t');
    await canvas.scrollIntoViewIfNeeded();
    const box = await canvas.boundingBox();
    const before = (await h.drawCounts())['x-t'];
    const y = box.y + box.height / 2;
    await h.page.mouse.move(box.x + box.width * 0.3, y);
    await h.page.mouse.down();
    await h.page.mouse.move(box.x + box.width * 0.45, y, { steps: 4 });
    await h.page.mouse.move(box.x + box.width * 0.6, y, { steps: 4 });
    await h.page.mouse.up();
    await h.settle();
    const text = await waitUntil(() => h.value('t'), (v) => v !== '30', { message: 't changed by dragging' });
    assert.equal(await h.page.locator('select[data-unit="t"]').inputValue(), 'ms', 't stays in ms');
    const t = parseFloat(text) * 1e-3;
    assert.ok(Number.isFinite(t) && t > 0.03, `dragging right moves t later than 30 ms: ${text}`);
    await waitUntil(() => h.readSi('x_at'), (v) => Math.abs(v - s.x(t)) <= 1e-6 * s.x_b, { message: `x_at = x(${t})` });
    await waitUntil(() => h.drawCounts(), (c) => c['x-t'] > before, { message: 'x-t redrawn' });
    assert.equal(h.query().get('t')?.replace(/ms$/, ''), text, 'the dragged t is in the URL');
    await noNaN();
    // A drag redraws only where the cursor, markers and legend were: the
    // plots must then look exactly as a fresh load of the same link draws them.
    for (const p of PLOTS) await h.showPlot(p);
    const dragged = await pixelHashes();
    await h.page.goto(h.page.url());
    for (const p of PLOTS) await h.canvasStats(p);
    assert.deepEqual(await pixelHashes(), dragged, 'every plot as freshly drawn');
  });

  test('a plot off screen is redrawn when it comes into view, as a fresh load draws it, and for printing', async () => {
    await h.openCalc('stopping', `case=spring&${BASE}`);
    const s = spring(1000, V10, 5e5);
    const offscreen = () => h.page.evaluate(() => document.querySelector('canvas[data-plot="energy"]').hasAttribute('data-offscreen'));
    await waitUntil(offscreen, (v) => v, { message: 'the last plot, below the window, is marked off screen' });
    const before = await h.drawCounts();
    await h.setInput('t', '20 ms');
    await waitUntil(() => h.readSi('x_at'), (v) => Math.abs(v - s.x(0.02)) <= REL * s.x(0.02), { message: 'x_at at 20 ms' });
    await h.settle();
    assert.ok(await offscreen(), 'still off screen');
    assert.equal((await h.drawCounts()).energy, before.energy, 'not redrawn while off screen');
    await h.waitRedrawn(['energy'], before, 'drawn when scrolled into view');
    const shown = (await pixelHashes()).energy;
    await h.page.goto(h.page.url());
    await h.canvasStats('energy');
    assert.equal((await pixelHashes()).energy, shown, 'as a fresh load draws it');
    // Printing draws the plots off screen too.
    await h.page.evaluate(() => window.scrollTo(0, 0));
    await waitUntil(offscreen, (v) => v, { message: 'off screen again' });
    const beforePrint = await h.drawCounts();
    await h.setInput('t', '40 ms');
    await waitUntil(() => h.readSi('x_at'), (v) => Math.abs(v - s.x(0.04)) <= REL * s.x(0.04), { message: 'x_at at 40 ms' });
    await h.settle();
    await h.page.pdf({ format: 'A4' });
    assert.ok((await h.drawCounts()).energy > beforePrint.energy, 'drawn for the printout');
  });

  test('the arrow keys move the cursor of a focused time plot', async () => {
    await h.openCalc('stopping', `case=spring&${BASE}`);
    const s = spring(1000, V10, 5e5);
    assert.equal(await h.page.getAttribute('canvas[data-plot="F-x"]', 'tabindex'), null, 'no cursor, no focus stop');
    await h.page.focus('canvas[data-plot="x-t"]');
    await h.page.keyboard.press('ArrowRight');
    await h.page.keyboard.press('ArrowRight');
    const text = await waitUntil(() => h.value('t'), (v) => v !== '30', { message: 't changed by the keys' });
    const t = parseFloat(text) * 1e-3;
    assert.ok(t > 0.03, `ArrowRight moves t later: ${text}`);
    await waitUntil(() => h.readSi('x_at'), (v) => Math.abs(v - s.x(t)) <= 1e-6 * s.x_b, { message: `x_at = x(${t})` });
    await h.page.keyboard.press('ArrowLeft');
    await waitUntil(() => h.value('t'), (v) => parseFloat(v) < parseFloat(text), { message: 'ArrowLeft moves t back' });
  });
});

describe('stopping: invalid inputs', () => {
  for (const [field, bad, fix] of [
    ['m', '-5', '1000'],
    ['k', '0', '500 N/mm'],
    ['v0', '', '10 km/h'],
    ['m', 'abc', '1000 kg'],
    ['k', 'abc', '500'],
    ['t', '-1', '30'],
  ]) {
    test(`${field} = ${JSON.stringify(bad)}: message, no results, no NaN; fixing it brings them back`, async () => {
      await h.openCalc('stopping', `case=spring&${BASE}`);
      const s = spring(1000, V10, 5e5);
      await expectSi({ x_b: s.x_b });
      await h.setInput(field, bad);
      await expectInvalid(field);
      await h.setInput(field, fix);
      await waitUntil(() => h.errorText(field), (t) => t === null, { message: `error for ${field} cleared` });
      await expectSi({ t_b: s.t_b, x_b: s.x_b, F_max: s.F_max, x_at: s.x(0.03) });
      assert.equal(await h.readValue('rebounds'), 'true');
      assert.ok(await h.canvasDrawn('x-t'), 'plot back');
      await noNaN();
    });
  }

  test('spring-friction F_t = abc: message on F_t', async () => {
    await h.openCalc('stopping', 'case=spring-friction&m=1000&v0=10km/h&k=5e5&F_t=20kN');
    await h.setInput('F_t', 'abc');
    await expectInvalid('F_t');
    await h.setInput('F_t', '20 kN');
    await expectSi({ t_b: 0.0563169749, x_b: 0.0905070832 });
  });
});

describe('stopping: design questions', () => {
  test('spring: k for F_allow = F_allow²/(m v0²), and for x_allow', async () => {
    await h.openCalc('stopping', `case=spring&${BASE}&F_allow=50kN&x_allow=150mm`);
    const mv2 = 1000 * V10 * V10;
    await expectSi({
      a_allow: 50,
      k_for_F_allow: 5e4 ** 2 / mv2,
      x_b_for_F_allow: mv2 / 5e4,
      k_for_x_allow: mv2 / 0.15 ** 2,
      F_max_for_x_allow: mv2 / 0.15,
    });
    await h.setInput('F_allow', '80 kN');
    await waitUntil(() => h.readSi('k_for_F_allow'), (v) => Math.abs(v - 8e4 ** 2 / mv2) <= REL * (8e4 ** 2 / mv2), { message: 'k for 80 kN' });
    assert.equal(await shownResult('F_t_for_F_allow'), false, 'no F_t design for a spring');
  });

  test('constant-force: F_t for x_allow = m v0²/(2 x_allow)', async () => {
    await h.openCalc('stopping', 'case=constant-force&m=1000&v0=10km/h&F_t=20kN&F_allow=50kN&x_allow=150mm');
    const mv2 = 1000 * V10 * V10;
    await expectSi({ F_t_for_x_allow: mv2 / (2 * 0.15), F_t_for_F_allow: 5e4, x_b_for_F_allow: mv2 / (2 * 5e4) });
    await h.setInput('x_allow', '0.3 m');
    await waitUntil(() => h.readSi('F_t_for_x_allow'), (v) => Math.abs(v - mv2 / 0.6) <= REL * (mv2 / 0.6), { message: 'F_t for 0.3 m' });
    assert.equal(await shownResult('k_for_x_allow'), false, 'no k design for a constant force');
  });

  test('spring-friction with F_allow below F_t: a design note, the stopping results stay', async () => {
    await h.openCalc('stopping', 'case=spring-friction&m=1000&v0=10km/h&k=5e5&F_t=20kN&F_allow=50kN');
    await h.waitSi('k_for_F_allow');
    assert.equal(await note('stopping.note.design_force').count(), 0, 'no design note while F_allow > F_t');
    await h.setInput('F_allow', '10 kN');
    await waitUntil(() => note('stopping.note.design_force').count(), (n) => n === 1, { message: 'design_force note' });
    assert.match(await note('stopping.note.design_force').textContent(), /\S{3}/);
    assert.equal(await h.errorText('F_allow'), null, 'an impossible design is a note, not an input error');
    await expectSi({ t_b: 0.0563169749, x_b: 0.0905070832, a_allow: 10 });
    assert.equal(await h.siAttr('k_for_F_allow'), null, 'no k for an impossible F_allow');
    assert.ok(await h.canvasDrawn('x-t'), 'plots stay');
    await noNaN();
  });
});

describe('stopping: presets', () => {
  const mv2 = (m, v) => m * v * v;
  const fr = { k: 5e5, F: 2e4 };
  const vis = viscous(1000, V10, 5e5, 3e4);
  const PRESETS = {
    'buffer-stop': {
      case: 'constant-force',
      si: { ...pick(constantForce(4e5, V10, 1e6), ['x_b', 't_b', 'F_max']), F_t_for_x_allow: mv2(4e5, V10) / 2 },
    },
    bumper: { case: 'spring', si: pick(spring(1000, V10, 5e5), ['x_b', 't_b', 'F_max']) },
    friction: {
      case: 'spring-friction',
      si: { x_b: 0.0905070832, t_b: 0.0563169749, x_b_book: 0.0842259987, F_max: fr.k * 0.0905070832 + fr.F },
    },
    viscous: { case: 'spring-viscous', si: { x_b: vis.x_b, t_b: vis.t_b, x_at: vis.x(0.03) }, regime: 'under' },
    // errata A2 row m 900 kg, v0 4 m/s, k 3e5 N/m, R 1.5 1/m
    quadratic: { case: 'spring-quadratic', si: { x_b: 0.1981802848, F_damper_initial: 0.5 * 900 * 1.5 * 16 } },
  };

  test('every preset button fills the fields and gives its results', async () => {
    await h.openCalc('stopping', 'case=spring-viscous&m=77&v0=3&k=123&b=5');
    const ids = await h.page.locator('button[data-preset]').evaluateAll((bs) => bs.map((b) => b.dataset.preset));
    assert.deepEqual(ids.sort(), Object.keys(PRESETS).sort(), 'the presets of stopping');
    for (const [id, p] of Object.entries(PRESETS)) {
      const hist = await h.historyLength();
      await h.page.locator(`button[data-preset="${id}"]`).click();
      await h.settle();
      await waitUntil(() => h.value('case'), (v) => v === p.case, { message: `preset ${id} sets case=${p.case}` });
      assert.ok((await h.historyLength()) > hist, `preset ${id} pushes a history entry`);
      for (const [out, v] of Object.entries(p.si)) {
        const got = await waitUntil(() => h.readSi(out), (x) => Math.abs(x - v) <= REL * Math.abs(v), { timeout: 2000 }).catch(() => h.readSi(out));
        assertClose(got, v, REL, `preset ${id}: ${out} (fields ${JSON.stringify(await h.values())}, v0 unit ${await h.page.locator('select[data-unit="v0"]').inputValue()})`, 1e-12);
      }
      if (p.regime) assert.equal(await h.readValue('regime'), p.regime);
      assert.equal(h.query().get('case') ?? 'spring', p.case, `URL case after preset ${id}`);
      await noNaN();
    }
    // field texts of the last two presets
    assert.match(await h.value('m'), /^900/);
    assert.match(await h.value('t'), /^20/);
  });
});

// ------------------------------------------------------------------------------------------------
describe('stopping-compare', () => {
  test('m 1000 kg, v0 10 km/h, x_b 150 mm: F_opt = E/x_b, peaks 1, 2, 2, 3 × F_opt', async () => {
    await h.openCalc('stopping-compare', 'm=1000&v0=10km/h&x_b=150mm');
    const E = 0.5 * 1000 * V10 * V10;
    const F = E / 0.15;
    await expectSi({
      E_kin: E, F_opt: F, a_opt: F / 1000,
      F_max_constant: F, F_max_falling: 2 * F, F_max_spring: 2 * F, F_max_square: 3 * F, a_max_square: (3 * F) / 1000,
      CFE_constant: 1, CFE_falling: 0.5, CFE_spring: 0.5, CFE_square: 1 / 3,
    });
    await expectAllPlotsDrawn(['forces', 'velocities'], 'stopping-compare');
    await h.setInput('x_b', '300 mm');
    await waitUntil(() => h.readSi('F_opt'), (v) => Math.abs(v - F / 2) <= REL * F, { message: 'F_opt halves with twice the distance' });
    await h.setInput('x_b', '-1');
    await expectInvalidGeneric('x_b');
    await noNaN();
  });
});

// ------------------------------------------------------------------------------------------------
describe('springs', () => {
  test('series 500000, 200000 N/m → k = 142857.14 N/m, C = 1/k; parallel → 700000', async () => {
    await h.openCalc('springs', 'k_list=500000,200000&arrangement=series');
    const ks = 1 / (1 / 5e5 + 1 / 2e5);
    await expectSi({ k: ks, C: 1 / ks });
    assertClose(ks, 142857.142857, 1e-9, 'reference');
    await expectAllPlotsDrawn(['characteristics'], 'springs');
    await h.setInput('arrangement', 'parallel');
    await waitUntil(() => h.readSi('k'), (v) => Math.abs(v - 7e5) <= REL * 7e5, { message: 'parallel k = 700000' });
    await expectSi({ C: 1 / 7e5 });
    assert.equal(h.query().get('arrangement'), 'parallel');
    await noNaN();
  });

  test('parallel by deep link, and a three-spring series list typed with units', async () => {
    await h.openCalc('springs', 'k_list=500000,200000&arrangement=parallel');
    await expectSi({ k: 7e5, C: 1 / 7e5 });
    // an SI deep link shows the list in N/m; switch the unit picker to N/mm and type
    assert.equal(await h.page.locator('select[data-unit="k_list"]').inputValue(), 'N/m');
    await h.setInput('arrangement', 'series');
    await h.setUnit('k_list', 'N/mm');
    await h.setInput('k_list', '100, 200, 300');
    const k = 1e3 / (1 / 100 + 1 / 200 + 1 / 300);
    await waitUntil(() => h.readSi('k'), (v) => Math.abs(v - k) <= REL * k, { message: 'series of three' });
  });

  test('invalid list item "500, -2" → alert, no data-si; fixed → results back', async () => {
    await h.openCalc('springs', 'k_list=500000,200000');
    await h.waitSi('k');
    await h.setInput('k_list', '500, -2');
    await expectInvalidGeneric('k_list');
    await h.setInput('k_list', '500, abc');
    await expectInvalidGeneric('k_list');
    await h.setInput('k_list', '500000, 200000'); // in N/m, the unit of the SI deep link
    await waitUntil(() => h.errorText('k_list'), (t) => t === null, { message: 'error cleared' });
    await expectSi({ k: 1 / (1 / 5e5 + 1 / 2e5) });
  });
});

// ------------------------------------------------------------------------------------------------
describe('springs-limited', () => {
  const k1 = 2e5, k2 = 1.2e6, d1 = 0.04;
  const xk = d1 * (1 + k1 / k2);
  const Fk = k1 * d1;
  const Ek = 0.5 * Fk * xk;
  const force = (x) => (x <= xk ? (Fk / xk) * x : Fk + (x - xk) * k2);
  const energy = (x) => (x <= xk ? 0.5 * (Fk / xk) * x * x : Ek + 0.5 * (x - xk) * (force(x) + Fk));
  const A8 = 'k1=2e5&k2=1.2e6&delta1=0.04';

  test('errata A8 example, given compression x = 0.06 m', async () => {
    await h.openCalc('springs-limited', `${A8}&given=compression&x=0.06`);
    assertClose(xk, 0.0466667, 1e-6, 'reference x_knee');
    await expectSi({ x_knee: xk, F_knee: 8000, E_knee: Ek, k_series: 1 / (1 / k1 + 1 / k2), F: force(0.06), E: energy(0.06) });
    assertClose(force(0.06), 24000, 1e-9, 'reference F');
    assert.equal(await h.readValue('beyond_knee'), 'true');
    assert.equal(await note('springs-limited.note.book_knee').count(), 1, 'the errata A8 note');
    await expectAllPlotsDrawn(['force', 'energy'], 'springs-limited');
    await h.setInput('x', '30 mm');
    await waitUntil(() => h.readSi('F'), (v) => Math.abs(v - force(0.03)) <= REL * force(0.03), { message: 'F below the knee' });
    assert.equal(await h.readValue('beyond_knee'), 'false');
    await noNaN();
  });

  test('energy mode: E = U(0.06 m) gives x = 0.06 m back', async () => {
    await h.openCalc('springs-limited', `${A8}&given=compression&x=0.06`);
    const E = await h.waitSi('E');
    assertClose(E, energy(0.06), REL, 'U(0.06)');
    await h.setInput('given', 'energy');
    assert.equal(await h.$in('x').isVisible(), false, 'x field hidden in energy mode');
    assert.ok(await h.$in('E').isVisible(), 'E field shown in energy mode');
    await h.setInput('E', `${E} J`);
    await waitUntil(() => h.readSi('x'), (v) => Math.abs(v - 0.06) <= REL * 0.06, { message: 'x back from E' });
    await expectSi({ F: force(0.06), E: energy(0.06) });
    assert.equal(h.query().get('given'), 'energy');
    await expectAllPlotsDrawn(['force', 'energy'], 'springs-limited energy');
    await noNaN();
  });

  test('impact mode: m 1000 kg at 10 km/h compresses the pair until U = ½ m v0²', async () => {
    await h.openCalc('springs-limited', `${A8}&given=impact&m=1000&v0=10km/h`);
    const Ekin = 0.5 * 1000 * V10 * V10;
    await expectSi({ E: Ekin });
    const x = await h.waitSi('x');
    assertClose(energy(x), Ekin, REL, 'U(x) = E_kin');
    await expectSi({ F: force(x) });
    assert.equal(await h.readValue('beyond_knee'), String(x > xk));
    assert.ok(await h.$in('m').isVisible() && !(await h.$in('x').isVisible()), 'impact fields shown, x hidden');
    await expectAllPlotsDrawn(['force', 'energy'], 'springs-limited impact');
    await h.setInput('m', '-3');
    await expectInvalidGeneric('m');
    await noNaN();
  });
});

/** An alert for `id` and no data-si on any result. */
async function expectInvalidGeneric(id) {
  const msg = await waitUntil(() => h.errorText(id), (t) => t !== null, { message: `[role=alert][data-err="${id}"] message` });
  assert.ok(msg.length > 2, `readable message for ${id}: ${msg}`);
  const outs = await h.outputs();
  assert.deepEqual(Object.entries(outs).filter(([, si]) => si !== null), [], `no data-si while ${id} is invalid`);
  await noNaN();
}

function pick(o, keys) {
  return Object.fromEntries(keys.map((k) => [k, o[k]]));
}
