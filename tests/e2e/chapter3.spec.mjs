// Chapter 3 calculators (stress waves): deep links with data-si, the wave staircase and its
// animation, units typed, presets, invalid input. Reference values from the closed forms
// (3.3), (3.4), (3.10), (3.13), (3.14) and the corrected (3.9) of errata A4; tolerance 1e-9
// unless stated.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { harness, assertClose, waitUntil } from './harness.mjs';

const h = harness();
const REL = 1e-9;

const E = 210e9;
const RHO = 7850;
const C = Math.sqrt(E / RHO);
const SIGMA0 = RHO * C; // v0 = 1 m/s
const T = 2 / C; // L = 1 m
const BAR_MASS = RHO * 1e-4 * 1;
const ALPHA = (1e-4 * RHO * C) / (5 * BAR_MASS);
const A4 = 'E=210GPa&rho=7850&S=1cm²&L=1&M=3.925&v0=1&end=fixed&window=6';
const BAR_PLOTS = ['staircase', 'profile', 'x-t'];

async function expectSi(expected, rel = REL) {
  for (const [id, v] of Object.entries(expected)) {
    const got = await h.waitSi(id);
    assertClose(got, v, rel, `[data-out="${id}"] data-si`, 1e-12);
  }
}

async function expectPlotsDrawn(ids) {
  assert.deepEqual((await h.plots()).sort(), [...ids].sort(), 'plots');
  for (const p of ids) {
    const s = await h.canvasStats(p);
    assert.ok(s.width > 0 && s.height > 0 && s.nonBackground >= 50, `plot ${p} drawn: ${JSON.stringify(s)}`);
  }
}

async function noNaN() {
  assert.deepEqual(await h.findNaN(), [], 'no NaN/undefined/Infinity on the page');
}

describe('wave-speeds', () => {
  test('deep link: steel, μ = 0.3 (3.3), (3.10), (3.11), (3.4)', async () => {
    await h.openCalc('wave-speeds', 'E=210GPa&rho=7850&mu=0.3&E_pl=2.1GPa&v0=1&L=1');
    const ratio = Math.sqrt(0.7 / (1.3 * 0.4));
    await expectSi({
      c: C,
      c1: ratio * C,
      c1_over_c: ratio,
      c2: Math.sqrt(E / 2.6 / RHO),
      c_pl: C / 10,
      sigma0: SIGMA0,
      transit_time: 1 / C,
      round_trip_time: 2 / C,
    });
    await expectPlotsDrawn(['c1-over-c']);
    await noNaN();
  });

  test('units typed: E = 44000 MPa, ρ = 1.95 g/cm³ is the book\'s concrete (4750 m/s)', async () => {
    await h.openCalc('wave-speeds');
    await h.setInput('E', '44000 MPa');
    await h.setInput('rho', '1.95 g/cm³');
    await waitUntil(() => h.readSi('c'), (v) => Math.abs(v - Math.sqrt(44e9 / 1950)) < 1e-6, { message: 'c of concrete' });
    assert.equal(Math.round(await h.readSi('c')), 4750);
  });

  test('μ = 0.5 is refused with a message; results show no number', async () => {
    await h.openCalc('wave-speeds', 'mu=0.3');
    await h.waitSi('c1');
    await h.setInput('mu', '0.5');
    const msg = await waitUntil(() => h.errorText('mu'), (t) => t !== null, { message: 'message for mu' });
    assert.ok(msg.length > 2);
    assert.equal(await h.siAttr('c1'), null, 'no c1 while mu is invalid');
    await noNaN();
    await h.setInput('mu', '0.45');
    await waitUntil(() => h.readSi('c1_over_c'), (v) => Math.abs(v - 1.947589) < 1e-6, { message: 'c1/c at 0.45' });
  });

  test('a given modulus of rigidity is used for c2', async () => {
    await h.openCalc('wave-speeds', 'shear=given&G=80GPa');
    await expectSi({ c2: Math.sqrt(80e9 / RHO) });
  });
});

describe('bar-impact', () => {
  test('deep link: the bar of errata A4 (M = 5ρSL): α, σ0, T, decay before the first reflection', async () => {
    await h.openCalc('bar-impact', `${A4}&t=0.25ms`);
    await expectSi({ c: C, sigma0: SIGMA0, T, alpha: ALPHA, mass_ratio: 0.2 });
    assertClose(await h.readSi('alpha'), 1034.44, 5e-6, 'alpha (errata A4)');
    await expectSi({ sigma_at: SIGMA0 * Math.exp(-ALPHA * 0.25e-3), v_mass_at: Math.exp(-ALPHA * 0.25e-3) });
    const sMax = await h.readSi('sigma_max');
    const tMax = await h.readSi('t_max');
    assert.ok(sMax > 2 * SIGMA0 && sMax < 4 * SIGMA0, `sigma_max = ${sMax / SIGMA0} σ0`);
    const n = tMax / T;
    assert.ok(n >= 1 && Math.abs(n - Math.round(n)) < 1e-9, `t_max just after a reflection: ${n} T`);
    assert.ok((await h.readSi('t_contact')) > T, 't_contact');
    assertClose(await h.readSi('sigma_quasistatic'), Math.sqrt((E * 5 * BAR_MASS) / 1e-4), 1e-3, 'σ_qs');
    assert.equal(await h.readValue('verdict'), 'wave');
    await expectPlotsDrawn(BAR_PLOTS);
    await noNaN();
  });

  test('massive striker on a fixed end (M=inf): the staircase 5σ0 on [2T, 3T), unbounded results absent', async () => {
    await h.openCalc('bar-impact', `E=210GPa&rho=7850&S=1cm²&L=1&M=inf&v0=1&end=fixed&window=5&t=${2.5 * T}`);
    await expectSi({ sigma_at: 5 * SIGMA0, alpha: 0, mass_ratio: 0 });
    assert.ok(await h.page.locator('input[type=checkbox][data-massive="M"]').isChecked(), 'massive ticked');
    for (const id of ['sigma_max', 't_max', 't_contact', 'v_mass_end']) {
      assert.equal(await h.siAttr(id), null, `${id} has no data-si for M = ∞`);
      const row = h.page.locator(`[data-out="${id}"]`);
      assert.ok(await row.isVisible(), `${id} row shown`);
      assert.equal((await row.textContent()).trim(), '—', `${id} shows "—" for M = ∞`);
    }
    await expectPlotsDrawn(BAR_PLOTS);
    await noNaN();
  });

  test('free far end: contact ends at 2L/c, tension and the spalling check', async () => {
    await h.openCalc('bar-impact', `E=210GPa&rho=7850&S=1cm²&L=1&M=0.785&v0=1&end=free&R_t=10MPa&window=4&t=0.1ms`);
    await expectSi({ t_contact: T, sigma_max: SIGMA0, t_max: 0 });
    const alpha = (1e-4 * RHO * C) / 0.785;
    await expectSi({ tension_max: SIGMA0 * (1 - Math.exp(-alpha * T)) }, 1e-9);
    assert.equal(await h.readValue('spalling'), 'spalls');
    const d = await h.readSi('spall_thickness');
    assertClose(d, (C / (2 * alpha)) * Math.log(SIGMA0 / (SIGMA0 - 10e6)), 1e-9, 'spall thickness');
    await h.setInput('R_t', '100 MPa');
    await waitUntil(() => h.readValue('spalling'), (v) => v === 'holds', { message: 'no spalling at 100 MPa' });
    await noNaN();
  });

  test('the animation starts, moves the probe and redraws; the keyboard pauses it', async () => {
    await h.openCalc('bar-impact', `${A4}&window=20&t=0`);
    const play = h.page.locator('button[data-play="profile"]');
    await play.waitFor({ state: 'visible' });
    const before = await h.drawCounts();
    await play.click();
    assert.equal(await play.getAttribute('aria-pressed'), 'true', 'playing');
    await waitUntil(() => h.readSi('sigma_at'), (v) => Number.isFinite(v) && Math.abs(v - SIGMA0) > 1e-3 * SIGMA0, {
      message: 'the probe moved',
    });
    // The plots on screen follow the animation; those off screen catch up when shown.
    const onScreen = await h.page.evaluate(() => [...document.querySelectorAll('canvas[data-plot]:not([data-offscreen])')].map((c) => c.dataset.plot));
    assert.ok(onScreen.includes('profile'), `the played plot is on screen: ${onScreen}`);
    await waitUntil(() => h.drawCounts(), (c) => onScreen.every((p) => c[p] > before[p] + 2), { message: 'plots on screen redrawn while playing' });
    await play.press('Enter');
    assert.equal(await play.getAttribute('aria-pressed'), 'false', 'paused by the keyboard');
    const paused = await h.value('t');
    await h.page.waitForTimeout(300);
    assert.equal(await h.value('t'), paused, 'paused: t keeps still');
    await h.waitRedrawn(BAR_PLOTS, before, 'redrawn for the paused probe');
    assert.notEqual(h.query().get('t'), '0', 'the URL follows the probe');
    await noNaN();
  });

  test('the animation stops by itself at the end of the window', async () => {
    await h.openCalc('bar-impact', 'E=210GPa&rho=7850&S=1cm²&L=1&M=3.925&v0=1&end=fixed&window=1&t=0');
    const play = h.page.locator('button[data-play="profile"]');
    await play.waitFor({ state: 'visible' });
    await play.click();
    assert.equal(await play.getAttribute('aria-pressed'), 'true', 'playing');
    await waitUntil(() => play.getAttribute('aria-pressed'), (v) => v === 'false', { timeout: 15000, message: 'stops at the window end' });
    const tEnd = parseFloat(await h.value('t'));
    const unit = await h.page.locator('select[data-unit="t"]').inputValue();
    const factor = { s: 1, ms: 1e-3, 'µs': 1e-6 }[unit];
    assertClose(tEnd * factor, T, 1e-3, 't at the end of the window');
    await noNaN();
  });

  test('dragging on the staircase moves the probe', async () => {
    await h.openCalc('bar-impact', `${A4}&t=0.25ms`);
    const canvas = h.page.locator('canvas[data-plot="staircase"]');
    await h.canvasStats('staircase');
    await canvas.scrollIntoViewIfNeeded();
    const box = await canvas.boundingBox();
    const y = box.y + box.height / 2;
    await h.page.mouse.move(box.x + box.width * 0.5, y);
    await h.page.mouse.down();
    await h.page.mouse.move(box.x + box.width * 0.7, y, { steps: 4 });
    await h.page.mouse.up();
    await h.settle();
    const text = await waitUntil(() => h.value('t'), (v) => v !== '0.25', { message: 't changed by dragging' });
    assert.ok(parseFloat(text) * 1e-3 > T, `later than one round trip: ${text}`);
  });

  test('units typed: S = 100 mm², M = 3925 g give the A4 values', async () => {
    await h.openCalc('bar-impact', A4);
    await h.setInput('S', '100 mm²');
    await h.setInput('M', '3925 g');
    await expectSi({ alpha: ALPHA, mass_ratio: 0.2 }, 1e-9);
  });

  for (const [field, bad] of [
    ['M', '-1'],
    ['S', '0'],
    ['L', 'abc'],
    ['window', '1000'],
    ['t', '-1'],
  ]) {
    test(`invalid ${field} = ${JSON.stringify(bad)}: message, no numbers, recovers`, async () => {
      await h.openCalc('bar-impact', A4);
      await h.waitSi('sigma_max');
      await h.setInput(field, bad);
      const msg = await waitUntil(() => h.errorText(field), (t) => t !== null, { message: `message for ${field}` });
      assert.ok(msg.length > 2, msg);
      for (const out of ['sigma_max', 'sigma_at', 'alpha']) assert.equal(await h.siAttr(out), null, `${out} without data-si`);
      await noNaN();
      await h.openCalc('bar-impact', A4);
      await h.waitSi('sigma_max');
    });
  }

  test('every preset computes and draws', async () => {
    await h.openCalc('bar-impact');
    const ids = await h.page.locator('button[data-preset]').evaluateAll((bs) => bs.map((b) => b.dataset.preset));
    assert.ok(ids.length >= 4);
    for (const id of ids) {
      await h.page.locator(`button[data-preset="${id}"]`).click();
      await h.settle();
      await h.waitSi('sigma0');
      await expectPlotsDrawn(BAR_PLOTS);
      await noNaN();
    }
  });
});

describe('hydraulic-shock', () => {
  test('deep link: water, sudden closure (3.13), (3.14)', async () => {
    await h.openCalc('hydraulic-shock', 'K=2.1GPa&rho=1000&v0=2&L_pipe=500&t_close=0');
    const c = Math.sqrt(2.1e9 / 1000);
    await expectSi({ c_h: c, p_h: 2 * Math.sqrt(1000 * 2.1e9), t_reflect: 1000 / c, p_max: 2 * Math.sqrt(1000 * 2.1e9) });
    assert.equal(await h.readValue('sudden'), 'true');
    await expectPlotsDrawn(['valve-pressure']);
    await noNaN();
  });

  test('gradual closure typed in seconds: p_max = p_h · 2L/(c t_close)', async () => {
    await h.openCalc('hydraulic-shock', 'K=2.1GPa&rho=1000&v0=2&L_pipe=500&t_close=0');
    await h.setInput('t_close', '3 s');
    const c = Math.sqrt(2.1e9 / 1000);
    const ph = 2 * Math.sqrt(1000 * 2.1e9);
    await waitUntil(() => h.readValue('sudden'), (v) => v === 'false', { message: 'gradual' });
    await expectSi({ p_max: (ph * (1000 / c)) / 3 });
    await noNaN();
  });

  test('invalid K: message, no numbers', async () => {
    await h.openCalc('hydraulic-shock');
    await h.waitSi('c_h');
    await h.setInput('K', '-2');
    await waitUntil(() => h.errorText('K'), (t) => t !== null, { message: 'message for K' });
    assert.equal(await h.siAttr('c_h'), null);
    await noNaN();
  });
});
