// Chapter 7 calculators (vibrations): every calculator by deep link with data-si read, plots
// drawn, the log-axis switch of forced-vibration, chain lists edited with the URL following,
// invalid input. Reference values from the closed forms (book example of 7.5 for the road).
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { harness, assertClose, waitUntil } from './harness.mjs';

const h = harness();

async function expectSi(expected, rel = 1e-6) {
  for (const [id, v] of Object.entries(expected)) {
    const got = await h.waitSi(id);
    assertClose(got, v, rel, `[data-out="${id}"] data-si`, 1e-12);
  }
}

async function expectPlotsDrawn(ids) {
  assert.deepEqual((await h.plots()).sort(), [...ids].sort(), 'plots on the page');
  for (const id of ids) assert.ok(await h.canvasDrawn(id), `canvas ${id} drawn`);
}

const listSi = async (id) => (await h.siAttr(id)).split(',').map(Number);

describe('forced-vibration', () => {
  const W = Math.sqrt(1e5 / 100);
  const xi = (eta, z) => 1 / Math.sqrt((1 - eta * eta) ** 2 + (2 * z * eta) ** 2);

  test('deep link: δ = 0.1 at Ω = 60 rad/s gives ξ, φ (atan2 lag), ξ_R; four plots drawn', async () => {
    const b = 2 * 0.1 * Math.sqrt(1e5 * 100);
    await h.openCalc('forced-vibration', `m=100&k=1e5&b=${b}&F0=1000&Omega=60`);
    const eta = 60 / W;
    await expectSi({
      omega: W,
      zeta: 0.1,
      eta,
      xi: xi(eta, 0.1),
      r: 0.01 * xi(eta, 0.1),
      phi: Math.atan2(0.2 * eta, 1 - eta * eta),
      eta_peak: Math.sqrt(0.98),
      xi_max: 1 / (0.2 * Math.sqrt(0.99)),
      xi_R: Math.sqrt(1 + (0.2 * eta) ** 2) * xi(eta, 0.1),
    });
    assert.ok((await h.readSi('phi')) > Math.PI / 2, 'lag above π/2 above resonance');
    await expectPlotsDrawn(['resonance', 'phase', 'transmissibility', 'response']);
    assert.deepEqual(await h.findNaN(), []);
  });

  test('Ω in rpm; undamped exact resonance: no infinite results, plots still drawn, no NaN', async () => {
    await h.openCalc('forced-vibration', `m=100&k=1e5&b=0&F0=1000&Omega=${W}`);
    await expectSi({ eta: 1, eta_peak: 1 });
    assert.equal(await h.siAttr('xi'), null, 'no ξ at undamped resonance');
    await expectPlotsDrawn(['resonance', 'phase', 'transmissibility', 'response']);
    assert.deepEqual(await h.findNaN(), []);
    await h.setUnit('Omega', 'rpm');
    await h.setInput('Omega', '600');
    await waitUntil(() => h.readSi('eta'), (v) => Math.abs(v - (600 * 2 * Math.PI) / 60 / W) < 1e-9, { message: 'η from 600 rpm' });
  });

  test('the axes switch sets log axes, is kept in the URL and redraws every plot', async () => {
    await h.openCalc('forced-vibration');
    await expectPlotsDrawn(['resonance', 'phase', 'transmissibility', 'response']);
    const before = await h.drawCounts();
    await h.setInput('axes', 'log');
    assert.equal(h.query().get('axes'), 'log');
    await waitUntil(
      () => h.drawCounts(),
      (n) => ['resonance', 'phase', 'transmissibility'].every((id) => n[id] > before[id]),
      { message: 'plots redrawn after the axis switch' },
    );
    await h.reload();
    assert.equal(await h.value('axes'), 'log', 'reload keeps log axes');
    await expectPlotsDrawn(['resonance', 'phase', 'transmissibility', 'response']);
  });

  test('invalid m: message, no results, no NaN; fixing it brings them back', async () => {
    await h.openCalc('forced-vibration');
    await h.waitSi('xi');
    await h.setInput('m', '-3');
    await waitUntil(() => h.errorText('m'), (t) => t !== null, { message: 'alert on m' });
    assert.equal(await h.siAttr('xi'), null);
    assert.deepEqual(await h.findNaN(), []);
    await h.setInput('m', '100');
    await h.waitSi('xi');
  });
});

describe('free and damped vibration', () => {
  test('free-vibration: ω, f, T, C, φ0; the spring mass adds one third', async () => {
    await h.openCalc('free-vibration', 'm=100&k=19620&x0=0.02&v0=0.5&m_s=0');
    const w = Math.sqrt(196.2);
    await expectSi({ omega: w, f: w / (2 * Math.PI), T: (2 * Math.PI) / w, C: Math.hypot(0.02, 0.5 / w), phi0: Math.atan2(0.02, 0.5 / w) });
    await expectPlotsDrawn(['displacement']);
    await h.setInput('m_s', '30');
    await waitUntil(() => h.readSi('omega'), (v) => Math.abs(v - Math.sqrt(19620 / 110)) < 1e-9, { message: 'ω with m + m_s/3' });
    assert.equal(h.query().get('m_s'), '30');
  });

  for (const [b, regime] of [['200', 'under'], [String(2 * Math.sqrt(19620 * 100)), 'critical'], ['8000', 'over']]) {
    test(`damped-vibration b = ${Number(b).toFixed(0)} N·s/m is ${regime}`, async () => {
      await h.openCalc('damped-vibration', `m=100&k=19620&b=${b}&x0=0.02&v0=0`);
      await waitUntil(() => h.readValue('regime'), (v) => v === regime, { message: `regime ${regime}` });
      await expectSi({ N: Number(b) / 200, zeta: Number(b) / (2 * Math.sqrt(19620 * 100)) });
      if (regime === 'under') {
        const N = 1, w1 = Math.sqrt(196.2 - 1);
        await expectSi({ omega_d: w1, log_dec: (2 * Math.PI * N) / w1, t_half: Math.LN2 / N });
      } else {
        assert.equal(await h.siAttr('omega_d'), null);
      }
      await expectPlotsDrawn(['displacement']);
      assert.deepEqual(await h.findNaN(), []);
    });
  }
});

describe('road, beam, shaft, hysteresis, absorber', () => {
  test('road-excitation: the book example at 5 and 20 m/s (78 mm, 1 mm)', async () => {
    await h.openCalc('road-excitation', 'm=100&k=19620&b=0&a=20mm&L=1&v=5');
    await expectSi({ omega: 14.00714, Omega: 15.70796, y0: 0.0776413, y0_signed: -0.0776413 }, 1e-5);
    await expectPlotsDrawn(['amplitude-speed']);
    await h.setInput('v', '20');
    await waitUntil(() => h.readSi('y0'), (v) => Math.abs(v - 0.001045942) < 1e-8, { message: 'y0 at 20 m/s' });
    assert.equal(h.query().get('v'), '20');
  });

  test('beam-vibration: k = 48EJ/l³, amplitude ξ·y_st (errata B9 note)', async () => {
    await h.openCalc('beam-vibration', 'E=210GPa&J=1000cm4&l=4&m=500&F0=1000&Omega=500rpm&b=0');
    const k = (48 * 210e9 * 1e-5) / 64;
    const eta = (500 * 2 * Math.PI) / 60 / Math.sqrt(k / 500);
    await expectSi({ k, y_st: 1000 / k, y0: 1000 / k / Math.abs(1 - eta * eta) });
    await expectPlotsDrawn(['resonance']);
  });

  test('shaft: critical speed and self-centring deflection', async () => {
    await h.openCalc('shaft', 'm=20&k=2e6&e=0.0001&Omega=1000');
    const wc = Math.sqrt(1e5);
    const eta2 = 1e6 / 1e5;
    await expectSi({ Omega_c: wc, delta: (1e-4 * eta2) / (1 - eta2), F_rigid: 20 * 1e-4 * 1e6 });
    await expectPlotsDrawn(['deflection']);
  });

  test('hysteresis: W = π F0 x0 sin φ, loop and time plots', async () => {
    await h.openCalc('hysteresis', 'F0=1000&x0=0.002&phi=30deg&omega=10Hz');
    await expectSi({ W: Math.PI * 2 * 0.5, T: 0.1 });
    await expectPlotsDrawn(['loop', 'time']);
  });

  test('absorber: tuned gives A1 = 0, A2 = −F0/k2; damping gives the Den Hartog values', async () => {
    await h.openCalc('absorber', 'm1=1000&k1=1e6&m2=100&k2=1e5&F0=300&Omega=31.6227766016838&b2=0');
    await expectSi({ Omega_tuned: Math.sqrt(1000), A2: -0.003 }, 1e-6);
    assert.ok(Math.abs(await h.readSi('A1')) < 1e-9, 'A1 = 0');
    await expectPlotsDrawn(['amplitudes']);
    await h.setInput('b2', '1000');
    const mu = 0.1;
    await expectSi({ zeta_opt: Math.sqrt((3 * mu) / (8 * (1 + mu) ** 3)), A1_peak_opt: 3e-4 * Math.sqrt(1 + 2 / mu) });
    assert.ok((await h.readSi('A1')) > 0, 'damped A1 is a magnitude');
    assert.deepEqual(await h.findNaN(), []);
  });
});

describe('modes', () => {
  const uniform = (n, m, k) => Array.from({ length: n }, (_, j) => 2 * Math.sqrt(k / m) * Math.sin(((j + 1) * Math.PI) / (2 * (n + 1))));

  test('deep link: three equal masses between walls give the analytic frequencies', async () => {
    await h.openCalc('modes', 'masses=1,1,1&springs=1000,1000,1000,1000');
    await waitUntil(() => h.siAttr('omegas'), (v) => v !== null, { message: 'omegas' });
    const got = await listSi('omegas');
    uniform(3, 1, 1000).forEach((w, j) => assertClose(got[j], w, 1e-9, `ω${j + 1}`));
    assert.equal(await h.readValue('ends'), 'fixed-fixed');
    // The mass-normalised shapes table: a header row and one row per mass; mode 1 of a
    // uniform fixed–fixed chain of unit masses is sin(iπ/4)/√2 (φᵀMφ = 1), up to its sign.
    const rows = (await h.readValue('shapes')).split(';').map((r) => r.split(','));
    assert.equal(rows.length, 4, 'header + 3 masses');
    [1, 2, 3].forEach((i) => assertClose(Math.abs(Number(rows[i][1].replace('−', '-'))), Math.sin((i * Math.PI) / 4) / Math.SQRT2, 1e-3, `φ1 of mass ${i}`));
    await expectPlotsDrawn(['shapes', 'frequencies']);
  });

  test('editing the lists: a mass added and a spring removed, URL follows, 2-DOF cross-check', async () => {
    await h.openCalc('modes', 'masses=1000,100&springs=1e6,1e5');
    await waitUntil(() => h.siAttr('omegas_closed'), (v) => v !== null, { message: '(7.79) shown for n = 2' });
    const [a, b] = await listSi('omegas');
    const [c, d] = await listSi('omegas_closed');
    assertClose(a, c, 1e-9, 'ω1');
    assertClose(b, d, 1e-9, 'ω2');
    // Add a third mass: with two springs... first the mismatch message on springs.
    await h.setInput('masses', '1000, 100, 10');
    await waitUntil(() => h.errorText('springs'), (t) => t !== null, { message: 'spring count message' });
    assert.equal(await h.siAttr('omegas'), null);
    assert.deepEqual(await h.findNaN(), []);
    await h.setInput('springs', '1000000, 100000, 10000');
    await waitUntil(() => h.siAttr('omegas'), (v) => v !== null && v.split(',').length === 3, { message: 'three frequencies' });
    assert.equal(await h.siAttr('omegas_closed'), null, 'no 2-DOF check for n = 3');
    assert.equal(h.query().get('masses'), '1000,100,10');
    assert.equal(h.query().get('springs'), '1000000,100000,10000');
    // Remove the last mass and spring again.
    await h.setInput('masses', '1000, 100');
    await h.setInput('springs', '1000000, 100000');
    await waitUntil(() => h.siAttr('omegas_closed'), (v) => v !== null, { message: 'back to two masses' });
    assert.equal(h.query().get('masses'), '1000,100');
  });

  test('200 masses: analytic frequencies, plots drawn; solve time measured', async () => {
    const n = 200;
    const masses = Array(n).fill(1).join(',');
    const springs = Array(n + 1).fill(1000).join(',');
    await h.openCalc('modes', `masses=${masses}&springs=${springs}`);
    await waitUntil(() => h.siAttr('omegas'), (v) => v !== null, { timeout: 15000, message: 'omegas for 200 DOF' });
    const got = await listSi('omegas');
    assert.equal(got.length, n);
    uniform(n, 1, 1000).forEach((w, j) => assertClose(got[j], w, 1e-9, `ω${j + 1}`));
    await expectPlotsDrawn(['shapes', 'frequencies']);
    // Time from an edit of the list to the redraw of both plots, median of a few runs.
    const times = await h.page.evaluate(async ({ a, b }) => {
      const el = document.querySelector('[data-in="springs"]');
      // The plots on screen: one off screen is redrawn when it comes near.
      const canvases = [...document.querySelectorAll('canvas[data-plot]:not([data-offscreen])')];
      const out = [];
      for (let i = 0; i < 7; i++) {
        const before = canvases.map((c) => Number(c.dataset.drawn ?? 0));
        el.value = i % 2 ? a : b;
        const t0 = performance.now();
        el.dispatchEvent(new Event('input', { bubbles: true }));
        await new Promise((r) => {
          const tick = () => (canvases.every((c, j) => Number(c.dataset.drawn ?? 0) > before[j]) ? r() : requestAnimationFrame(tick));
          tick();
        });
        out.push(performance.now() - t0);
      }
      return out;
    }, { a: springs, b: Array(n + 1).fill(1200).join(',') });
    times.sort((x, y) => x - y);
    console.log(`modes 200 DOF: edit → solve → redraw median ${times[3].toFixed(1)} ms (runs ${times.map((t) => t.toFixed(1)).join(', ')})`);
  });

  test('invalid mass item: message on masses, no results', async () => {
    await h.openCalc('modes', 'masses=1,1&springs=10,10');
    await h.waitSi('n');
    await h.setInput('masses', '1, -2');
    await waitUntil(() => h.errorText('masses'), (t) => t !== null, { message: 'alert on masses' });
    assert.equal(await h.siAttr('omegas'), null);
    assert.deepEqual(await h.findNaN(), []);
  });
});

test('index lists the nine chapter-7 calculators', async () => {
  await h.open('');
  for (const id of ['free-vibration', 'damped-vibration', 'forced-vibration', 'road-excitation', 'beam-vibration', 'shaft', 'hysteresis', 'absorber', 'modes']) {
    const n = await h.page.locator(`a[href*="c=${id}"]`).count();
    assert.ok(n >= 1, `index links ${id}`);
  }
});

describe('the working of chapter 7 (#26)', () => {
  const working = (id) =>
    h.page.evaluate((id) => {
      const e = document.querySelector(`[data-working="${CSS.escape(id)}"]`);
      return e && e.checkVisibility() ? e.textContent.replace(/\s+/g, ' ').trim() : null;
    }, id);
  const shown = (id) => h.page.evaluate((id) => document.querySelector(`[data-out="${CSS.escape(id)}"]`).textContent.trim(), id);

  test('damped-vibration with work=1: ω₁ (7.11) worked out to the result shown', async () => {
    await h.openCalc('damped-vibration', 'show=formulas&work=1');
    await h.waitSi('omega_d');
    const line = await waitUntil(() => working('omega_d'), (t) => t !== null, { message: 'a working line for omega_d' });
    assert.ok(line.endsWith(`${await shown('omega_d')} rad/s`), line);
  });

  test('modes with work=1: the frequencies say they come from an eigenvalue problem', async () => {
    await h.openCalc('modes', 'masses=1000,100&springs=1000kN/m,100kN/m&show=formulas&work=1');
    await h.waitSi('omegas');
    const notes = await waitUntil(
      () => h.page.evaluate(() => [...document.querySelectorAll('.working-note')].map((n) => n.textContent)),
      (n) => n.length > 0,
      { message: 'working notes' },
    );
    assert.ok(notes.some((n) => /eigenvalue/.test(n) && /Cholesky/.test(n)), JSON.stringify(notes));
  });
});
