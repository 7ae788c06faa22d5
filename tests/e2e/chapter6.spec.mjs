// Chapter 6 calculators (impact-damping elements, shock-absorber sizing):
// deep links read through data-si, list inputs and results, plots drawn,
// values typed with units, invalid input. Reference values by hand
// calculation (see tests/chapter6.rs for the derivations).
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { harness, assertClose, waitUntil } from './harness.mjs';

const h = harness();

const CALCS = ['ring', 'zigzag', 'cellular', 'tube', 'gas-cushion', 'hydraulic-damper', 'shock-absorber-sizing'];

async function expectSi(expected, rel = 1e-6) {
  for (const [id, v] of Object.entries(expected)) {
    assertClose(await h.waitSi(id), v, rel, `[data-out="${id}"] data-si`, 1e-12);
  }
}

async function listSi(id) {
  const si = await waitUntil(() => h.siAttr(id), (v) => v !== null, { message: `data-si of list ${id}` });
  return si.split(',').map(Number);
}

async function expectInvalid(id, dependents) {
  const msg = await waitUntil(() => h.errorText(id), (t) => t !== null, { message: `[role=alert][data-err="${id}"] message` });
  assert.ok(msg.length > 2, `readable message for ${id}: ${msg}`);
  for (const out of dependents) assert.equal(await h.siAttr(out), null, `${out} has no data-si while ${id} is invalid`);
  assert.deepEqual(await h.findNaN(), [], 'no NaN on the page');
  return msg;
}

describe('every chapter-6 calculator opens from the index and by deep link', () => {
  test('the index lists all seven', async () => {
    await h.open('');
    for (const id of CALCS) {
      const links = await h.page.locator(`a[href*="c=${id}"]`).count();
      assert.ok(links >= 1, `index links to ${id}`);
    }
  });

  for (const id of CALCS) {
    test(`${id}: defaults compute, finite results, every plot drawn`, async () => {
      await h.openCalc(id);
      const outs = await h.outputs();
      const numeric = Object.entries(outs).filter(([, si]) => si !== null);
      assert.ok(numeric.length >= 2, `${id} has numeric results`);
      for (const [out, si] of numeric) {
        for (const v of si.split(',')) assert.ok(Number.isFinite(parseFloat(v)), `${id}.${out} finite: ${si}`);
      }
      assert.equal(await h.page.locator('[role="alert"][data-err]').filter({ hasText: /\S/ }).count(), 0, 'no error for the defaults');
      const plots = await h.plots();
      assert.ok(plots.length >= 1, `${id} draws a plot`);
      for (const p of plots) assert.ok(await h.canvasDrawn(p), `${id}/${p} is not blank`);
      assert.deepEqual(await h.findNaN(), []);
      await h.screenshot(`chapter6-${id}`);
    });
  }
});

describe('gas-cushion', () => {
  test('errata A5: 1 L at 1 bar to half, isothermal and adiabatic', async () => {
    await h.openCalc('gas-cushion', 'p0=1bar&H0=100mm&S=0.01&n=1&delta=50mm');
    await expectSi({ E_gas: 69.31472, W_body: 19.31472, V0: 0.001, V: 0.0005, p_ratio: 2 });
    assert.equal(await h.siAttr('E_book'), null, 'no book value for n = 1');
    await h.setInput('n', '1.4');
    await waitUntil(() => h.readSi('E_gas'), (v) => Math.abs(v - 79.87698) < 1e-3, { message: 'E_gas for n = 1.4' });
    await expectSi({ W_body: 29.87698, E_book: -79.87698 });
  });

  test('6.7: 10 % and 20 % compression raise the pressure by 16 % and 37 %', async () => {
    await h.openCalc('gas-cushion', 'n=1.4&H0=0.1&delta=0.01');
    assert.equal(Math.round((await h.waitSi('p_ratio') - 1) * 100), 16);
    await h.setInput('delta', '20 mm');
    await waitUntil(() => h.readSi('p_ratio'), (v) => Math.round((v - 1) * 100) === 37, { message: '+37 %' });
  });

  test('the energy given: the compression that takes it from the body', async () => {
    await h.openCalc('gas-cushion', 'given=energy&E=10');
    await expectSi({ W_body: 10 }, 1e-9);
    const delta = await h.readSi('delta');
    assert.ok(delta > 0 && delta < 0.1, `delta inside the cushion: ${delta}`);
    await h.setInput('E', '0.02 kJ');
    await waitUntil(() => h.readSi('W_body'), (v) => Math.abs(v - 20) < 1e-6, { message: 'W_body = 20 J typed as 0.02 kJ' });
  });

  test('a compression beyond the height is refused with a sentence', async () => {
    await h.openCalc('gas-cushion', 'delta=150mm');
    const msg = await expectInvalid('delta', ['p', 'F', 'E_gas']);
    assert.match(msg, /height/);
  });
});

describe('hydraulic-damper', () => {
  test('design values and the lists at the positions', async () => {
    await h.openCalc('hydraulic-damper', 'm=500&v0=1.5&x_b=0.05&m_real=750&v0_real=1.5&x_rel=0.25,0.5,0.9');
    await expectSi({ a_b: 22.5, F_b: 11250, W: 562.5, velocity_exponent: 1 / 3, F_initial_real: 11250 });
    const v = await listSi('v_at');
    const f = await listSi('F_at');
    [0.25, 0.5, 0.9].forEach((u, k) => {
      assertClose(v[k], 1.5 * (1 - u) ** (1 / 3), 1e-9, `v_at[${k}]`);
      assertClose(f[k], 11250 * (1 - u) ** (2 / 3 - 1), 1e-9, `F_at[${k}]`);
    });
    const notes = await h.page.locator('body').textContent();
    assert.match(notes, /without bound/, 'says the force is unbounded at the end of the stroke');
  });

  test('typing a list of positions and a lighter body', async () => {
    await h.openCalc('hydraulic-damper');
    await h.setInput('x_rel', '0.5, 0.75');
    await waitUntil(() => h.siAttr('S_at'), (s) => s !== null && s.split(',').length === 2, { message: 'two orifice areas' });
    await h.setInput('m_real', '200 kg');
    await waitUntil(() => h.siAttr('t_b_real'), (s) => s === null, { message: 'no t_b_real for m′ ≤ m/2' });
    assert.match(await h.page.locator('body').textContent(), /never reaches/);
  });

  test('a position outside the stroke is refused', async () => {
    await h.openCalc('hydraulic-damper', 'x_rel=0.5,1.2');
    await expectInvalid('x_rel', ['a_b', 'F_b']);
  });
});

describe('ring', () => {
  test('(6.2), (6.3): 0.3183 FR and −0.1817 FR; corrected collapse beside the book', async () => {
    await h.openCalc('ring', 'n=2&F=1000&R=0.05');
    await expectSi({ M_A: 50 / Math.PI, M_B: 50 * (1 / Math.PI - 0.5), cA: 1 / Math.PI });
    const mPl = 250e6 * (0.02 * 0.003 ** 2) / 4;
    await expectSi({ M_pl: mPl, F_collapse: 4 * mPl / 0.05, W_flatten_mechanism: 2 * Math.PI * mPl, W_flatten_book: 4 * mPl, W_const_force_2R: 8 * mPl });
    await h.setInput('n', '4');
    await waitUntil(() => h.readSi('F_collapse'), (v) => Math.abs(v - (4 * mPl / 0.05) / Math.tan(Math.PI / 8)) < 1e-6, { message: 'n = 4: cot(π/8)' });
    await expectSi({ F_collapse_book: (4 * mPl / 0.05) / Math.sin(Math.PI / 4) });
    assert.equal(await h.siAttr('W_flatten_mechanism'), null, 'flattening works only for n = 2');
  });

  test('round section typed in mm, plane strain', async () => {
    await h.openCalc('ring', 'section=round&d=5mm&n=2&R=30mm&sigma_Y=300MPa');
    await expectSi({ Z_pl: 0.005 ** 3 / 6 });
    const mPl = await h.readSi('M_pl');
    await h.setInput('plane_strain', 'on');
    await waitUntil(() => h.readSi('M_pl'), (v) => Math.abs(v / mPl - 2 / Math.sqrt(3)) < 1e-9, { message: 'M_pl × 2/√3' });
    assert.match(await h.page.locator('body').textContent(), /4\/3/, 'says the book uses 4/3');
  });

  test('a fractional number of forces is refused', async () => {
    await h.openCalc('ring', 'n=3.5');
    await expectInvalid('n', ['M_A', 'F_collapse']);
  });
});

describe('shock-absorber-sizing', () => {
  test('horizontal: totals against the hand computation', async () => {
    await h.openCalc('shock-absorber-sizing', 'motion=horizontal&m=100&v=1.5&F=400&s=0.05&cycles=500/h&eta=0.85&count=2');
    await expectSi({ E_kin: 112.5, E_drive: 20, E_total: 132.5, E_hour: 66250, m_eff: 117.77778, F_peak: 3117.6471, E_total_each: 66.25 });
  });

  test('rotating, typed with units', async () => {
    await h.openCalc('shock-absorber-sizing', 'motion=rotating');
    await h.setInput('J', '20 kg·m²');
    await h.setInput('omega', '2 rad/s');
    await h.setInput('T', '50 N·m');
    await h.setInput('R', '500 mm');
    await h.setInput('s', '25 mm');
    await waitUntil(() => h.readSi('E_total'), (v) => Math.abs(v - 42.5) < 1e-9, { message: 'E_total = 42.5 J' });
    await expectSi({ E_kin: 40, m_eff: 85, v_impact: 1 });
  });

  test('a fractional number of absorbers is refused', async () => {
    await h.openCalc('shock-absorber-sizing', 'count=1.5');
    await waitUntil(() => h.page.locator('[role="alert"]').filter({ hasText: /whole number/ }).count(), (n) => n >= 1, { message: 'whole-number message' });
    assert.equal(await h.siAttr('E_total'), null);
  });
});

describe('cellular, tube, zigzag', () => {
  test('cellular: buckling stress of clamped walls and the layer thickness', async () => {
    await h.openCalc('cellular', 'rho_rel=0.03&t=0.025mm&L=6mm&E=70GPa&c_end=0.25&sigma_pl=1.5MPa&E_star=300MPa&eps_d=0.75&A=0.01&E_abs=500');
    const sigmaCr = (Math.PI ** 2 / 3) * 70e9 * (0.025 / 6) ** 2;
    const w = 1.5e6 * (0.75 - 0.5 * 0.005);
    await expectSi({ sigma_cr: sigmaCr, sigma_cr_book: sigmaCr / 16, porosity: 0.97, thickness: 500 / (0.01 * w) });
    await h.setInput('density', 'densities');
    await h.setInput('rho_star', '81 kg/m³');
    await h.setInput('rho', '2.7 g/cm³');
    await waitUntil(() => h.readSi('r'), (v) => Math.abs(v - 0.03) < 1e-12, { message: 'r from the two densities' });
  });

  test('tube: the work of a measured record', async () => {
    await h.openCalc('tube', 'x=0.4&record=list&F_list=0,10000,10000,10000,10000');
    await expectSi({ W_list: 3500, F_peak_list: 10000, CFE: 0.875 });
    await h.setInput('F_list', '0 kN, 5 kN, 5 kN');
    await waitUntil(() => h.readSi('W_list'), (v) => Math.abs(v - 1500) < 1e-9, { message: 'W_list of the typed record' });
  });

  test('zigzag: M = F a and an invalid arm', async () => {
    await h.openCalc('zigzag', 'F=200&a=0.02');
    await expectSi({ M: 4 });
    await h.setInput('a', '-5 mm');
    await expectInvalid('a', ['M', 'F_Y']);
  });
});

describe('the working of chapter 6 (#26)', () => {
  /** The text of the [data-working=id] line, whitespace collapsed. */
  const working = (id) =>
    h.page.evaluate((id) => {
      const e = document.querySelector(`[data-working="${CSS.escape(id)}"]`);
      return e && e.checkVisibility() ? e.textContent.replace(/\s+/g, ' ').trim() : null;
    }, id);
  const shown = (id) => h.page.evaluate((id) => document.querySelector(`[data-out="${CSS.escape(id)}"]`).textContent.trim(), id);

  test('ring with work=1: the corrected collapse load (6.11*) with cot, worked out to the result shown', async () => {
    await h.openCalc('ring', 'n=4&section=rectangle&b=20mm&h=3mm&R=50mm&sigma_Y=250MPa&show=formulas&work=1');
    await h.waitSi('F_collapse');
    const line = await waitUntil(() => working('F_collapse'), (t) => t !== null, { message: 'a working line for F_collapse' });
    assert.ok(line.includes('cot') && line.includes('50 mm'), line);
    assert.ok(line.endsWith(`${await shown('F_collapse')} kN`), line);
    // The book's form beside it, worked out too.
    assert.ok((await working('F_collapse_book')).endsWith(`${await shown('F_collapse_book')} kN`));
  });

  test('shock-absorber-sizing in Czech: the working of F_peak with decimal commas', async () => {
    await h.openCalc('shock-absorber-sizing', 'lang=cs&work=1&show=formulas');
    await h.waitSi('F_peak');
    const line = await waitUntil(() => working('F_peak'), (t) => t !== null, { message: 'a working line for F_peak' });
    assert.ok(line.includes('0,85'), line);
    assert.ok(line.endsWith(`${await shown('F_peak')} kN`), line);
  });
});
