// Chapter 5 calculators (materials and components): every calculator by deep link with data-si
// read against closed forms and the book's values (book-examples.md rows 53–80, errata A7, A9, B15,
// C2), plots drawn, values typed with units, presets, choice inputs and invalid input.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { harness, assertClose, waitUntil } from './harness.mjs';

const h = harness();

async function expectSi(expected, rel = 1e-6) {
  for (const [id, v] of Object.entries(expected)) {
    assertClose(await h.waitSi(id), v, rel, `[data-out="${id}"] data-si`, 1e-15);
  }
}

async function expectPlots(ids) {
  assert.deepEqual((await h.plots()).sort(), [...ids].sort(), 'plots');
  for (const p of ids) {
    const s = await h.canvasStats(p);
    assert.ok(s.width > 0 && s.height > 0 && s.nonBackground >= 50, `plot ${p} is drawn: ${JSON.stringify(s)}`);
  }
}

async function noNaN() {
  assert.deepEqual(await h.findNaN(), [], 'no NaN/undefined/Infinity on the page');
}

/** Input `id` rejected: a role=alert message and no result with data-si. */
async function expectInvalid(id) {
  const msg = await waitUntil(() => h.errorText(id), (t) => t !== null, { message: `[data-err="${id}"] message` });
  assert.ok(msg.length > 2, `readable message for ${id}: ${msg}`);
  const outs = await h.outputs();
  assert.deepEqual(Object.entries(outs).filter(([, si]) => si !== null), [], `no data-si while ${id} is invalid`);
  await noNaN();
}

const note = (key) => h.page.locator(`[data-note="${key}"]`);

describe('ball-on-beam (5.9)', () => {
  test('Example 1 by preset: F 49.2 N, σ 82.0 and 111.9 MPa, energy plot', async () => {
    await h.openCalc('ball-on-beam');
    await h.page.locator('button[data-preset="example-1"]').click();
    await h.settle();
    await expectSi({ F: 49.18259, sigma_bend: 8.197098e7, sigma_cont: 1.11929e8, C0: 1.322751e-5, C_cont: 2.60486e-7, U_cont: 6.879075e-5 }, 2e-5);
    assert.equal(await h.readValue('verdict'), 'breaks-both');
    assert.equal(await note('ball-on-beam.note.book_example_1').count(), 1);
    await expectPlots(['energy']);
    await noNaN();
  });

  test('Example 2 by deep link (contact only): 0.016592 N, 5021 MPa, 836.8 MPa, corrected E_e', async () => {
    await h.openCalc('ball-on-beam', 'm=2.0943951e-9&v0=1&R_ball=0.01mm&E_ball=370GPa&mu_ball=0.25&E_beam=70GPa&mu_beam=0.25&bending=contact-only');
    await expectSi({ F: 0.01659232, p0: 5.02096e9, sigma_cont: 8.368266e8, E_e: 6.278788e10, R_e: 1e-5 }, 2e-6);
    assert.equal(await note('ball-on-beam.note.book_e_e').count(), 1, 'the A9 note');
    assert.match(await note('ball-on-beam.note.book_e_e').textContent(), /67\.7849/);
    await expectPlots(['energy']);
  });

  test('compliances: typed in units; C0 = 0 is contact only; both zero is a message', async () => {
    await h.openCalc('ball-on-beam', 'mode=compliances');
    await h.setInput('E_imp', '1.047e-9 J');
    await h.setInput('C0', '0');
    await h.setInput('C_cont', '2.425e-6 m/N^(2/3)');
    await expectSi({ F: Math.pow((5 * 1.047e-9) / (2 * 2.425e-6), 0.6) }, 1e-9);
    await h.setInput('C_cont', '0');
    const msg = await waitUntil(() => h.errorText('C_cont'), (t) => t !== null, { message: 'both-zero message' });
    assert.match(msg, /C0 and C_cont/);
    await noNaN();
  });

  test('invalid: a Poisson ratio above 0.5 is refused', async () => {
    await h.openCalc('ball-on-beam', 'mu_beam=0.7');
    await expectInvalid('mu_beam');
  });
});

describe('plastic-bending (5.5)', () => {
  const b = 0.02, hh = 0.04, sy = 235e6;
  const MK = (sy * b * hh * hh) / 6, MM = (sy * b * hh * hh) / 4;
  test('elastic–plastic state by deep link: z_e from (5.11), residual stresses, four plots', async () => {
    await h.openCalc('plastic-bending', 'b=20mm&h=40mm&sigma_Y=235MPa&l=1m&M=1600N·m');
    const ze = Math.sqrt(3 * ((hh * hh) / 4 - 1600 / (sy * b)));
    const J = (b * hh ** 3) / 12;
    await expectSi({ M_K: MK, M_M: MM, ratio: 1.5, z_e: ze, curvature_ratio: hh / 2 / ze, sigma_res_surface: sy - 1600 / ((b * hh * hh) / 6), sigma_res_at_ze: sy - (1600 * ze) / J, F_K: 4 * MK, F_M: 4 * MM });
    assert.equal(await h.readValue('state'), 'elastic-plastic');
    await expectPlots(['stress', 'residual', 'moment', 'zone']);
    await noNaN();
  });

  test('M ≥ M_M: "plastic hinge: the beam collapses", no state numbers', async () => {
    await h.openCalc('plastic-bending', 'M=2kN·m');
    assert.equal(await h.readValue('state'), 'plastic-hinge');
    assert.equal(await note('plastic-bending.note.hinge').count(), 1);
    for (const id of ['z_e', 'curvature_ratio', 'sigma_res_surface', 'sigma_res_at_ze']) {
      assert.equal(await h.siAttr(id), null, `${id} has no value at the hinge`);
    }
    await expectSi({ M_M: MM });
    await expectPlots(['stress', 'residual', 'moment', 'zone']);
    await noNaN();
  });

  test('invalid: a negative moment', async () => {
    await h.openCalc('plastic-bending');
    await h.setInput('M', '-5');
    await expectInvalid('M');
  });
});

describe('section-moduli (Table 5.1)', () => {
  test('every shape: Z, Z_pl, ratio; circle 1.698; drawn to scale', async () => {
    await h.openCalc('section-moduli', 'shape=circle&D=40mm');
    await expectSi({ ratio: 32 / (6 * Math.PI), Z_pl: 0.04 ** 3 / 6, Z: (Math.PI * 0.04 ** 3) / 32 });
    await expectPlots(['section']);
    await h.setInput('shape', 'tube');
    await h.setInput('d', '3 cm');
    await expectSi({ Z_pl: (0.04 ** 3 - 0.03 ** 3) / 6, S: (Math.PI * (0.04 ** 2 - 0.03 ** 2)) / 4 });
    await h.setInput('shape', 'i-beam');
    const [B, H, tf, tw] = [0.1, 0.2, 0.0085, 0.0056];
    await expectSi({ Z_pl: B * tf * (H - tf) + (tw * (H - 2 * tf) ** 2) / 4, J: (B * H ** 3 - (B - tw) * (H - 2 * tf) ** 3) / 12 });
    await expectPlots(['section']);
    await h.setInput('shape', 'rectangle');
    await expectSi({ ratio: 1.5 });
  });

  test('invalid: a bore larger than the tube', async () => {
    await h.openCalc('section-moduli', 'shape=tube&D=40mm&d=50mm');
    await expectInvalid('d');
  });
});

describe('buckling (5.6)', () => {
  test('ends switched: K = 1, 0.5, 2, 0.6992; σ_max = (1 + 8c) σ_tl at d = D with the mode\'s moment factor c; plot', async () => {
    await h.openCalc('buckling');
    const J = (Math.PI * 0.02 ** 4) / 64;
    const betaL = 4.493409457909064;
    const ends = [
      ['pinned-pinned', 1, 1],
      ['clamped-clamped', 0.5, 0.5],
      ['clamped-free', 2, 1],
      ['clamped-pinned', Math.PI / betaL, Math.sqrt(1 + betaL ** 2) / (2 * Math.PI)],
    ];
    for (const [end, K, c] of ends) {
      await h.setInput('ends', end);
      await expectSi({ K, F_cr: (Math.PI ** 2 * 210e9 * 7853.98e-12) / K ** 2, moment_factor: c, sigma_max_ratio: 1 + 8 * c }, 1e-5);
    }
    assertClose(J, 7853.98e-12, 1e-6, 'J of the default bar');
    await expectPlots(['sigma-slenderness']);
    await noNaN();
  });

  test('a short bar yields before it buckles', async () => {
    await h.openCalc('buckling', 'l=20cm');
    assert.equal(await h.readValue('euler_valid'), 'false');
    assert.equal(await note('buckling.note.yields_first').count(), 1);
  });

  test('invalid: zero length', async () => {
    await h.openCalc('buckling', 'l=1');
    await h.setInput('l', '0');
    await expectInvalid('l');
  });
});

describe('stress-strain, material-tests, viscoelastic (5.2–5.3)', () => {
  test('stress-strain: ideal material at 2 %, energy shaded; stress above σ_Y refused', async () => {
    await h.openCalc('stress-strain', 'model=ideal&eps=0.02');
    await expectSi({ sigma: 235e6, w: 235e6 * (0.02 - 235e6 / 210e9 / 2), w_el: (235e6 ** 2) / 2 / 210e9 });
    await expectPlots(['diagram']);
    await h.setInput('given', 'stress');
    await h.setInput('sigma', '300 MPa');
    const outs = await waitUntil(() => h.siAttr('w'), (v) => v === null, { message: 'no result above σ_Y' });
    assert.equal(outs, null);
    await noNaN();
  });

  test('stress-strain: bilinear from a stress given in GPa', async () => {
    await h.openCalc('stress-strain', 'model=bilinear&given=stress&sigma=0.3GPa&E_pl=2GPa');
    await expectSi({ eps: 235e6 / 210e9 + (300e6 - 235e6) / 2e9 });
  });

  test('material-tests: A, Z, KC in J/cm² and the two demands', async () => {
    await h.openCalc('material-tests', 'L0=50mm&Lu=63mm&S0=78.54mm²&Su=35mm²&K=150&S_notch=0.8cm²');
    await expectSi({ A: 0.26, Z: 1 - 35 / 78.54, KC: 150 / 0.8e-4 });
    assert.equal(await h.readValue('ductility_ok'), 'true');
    await h.setInput('Lu', '55 mm');
    await expectSi({ A: 0.1 });
    assert.equal(await h.readValue('ductility_ok'), 'false');
    await h.setInput('Lu', '40 mm');
    await expectInvalid('Lu');
  });

  test('viscoelastic: SLS creep and recovery, limits, plot; Prony lists of unequal length refused', async () => {
    await h.openCalc('viscoelastic', 'model=sls&E=2GPa&E2=1GPa&eta=500GPa·s&sigma0=10MPa&t_hold=1000&t_end=3000&t=500');
    const tau = 500;
    await expectSi({ eps_0: 10e6 / 2e9, eps_inf: 10e6 / 2e9 + 10e6 / 1e9, eps_at: 10e6 / 2e9 + (10e6 / 1e9) * (1 - Math.exp(-500 / tau)) });
    assert.deepEqual((await h.siAttr('tau')).split(',').map(Number), [500]);
    await expectPlots(['creep']);
    await h.setInput('model', 'prony');
    await h.setInput('tau_list', '10');
    await expectInvalid('tau_list');
  });
});

describe('notch and fracture (5.7–5.8)', () => {
  test('notch: σ_max = α σ_nom, σ_nom,fail = σ_p/α', async () => {
    await h.openCalc('notch', 'alpha=2.5&sigma_nom=30MPa&sigma_p=90MPa');
    await expectSi({ sigma_max: 75e6, sigma_nom_fail: 36e6 });
    await h.setInput('alpha', '0.5');
    await expectInvalid('alpha');
  });

  test('fracture: glass preset, K_I, σ_cr, l_cr, G from (5.27); plot', async () => {
    await h.openCalc('fracture');
    await h.page.locator('button[data-preset="glass"]').click();
    await h.settle();
    const [K, Y, s, l, E, nu] = [0.75e6, 1.98, 50e6, 5e-5, 70e9, 0.22];
    const KI = s * Y * Math.sqrt(l);
    await expectSi({ K_I: KI, sigma_cr: K / (Y * Math.sqrt(l)), l_cr: (K / (Y * s)) ** 2, G_C: (K * K * (1 - nu * nu)) / E, safety_factor: K / KI });
    assert.equal(await h.readValue('fails'), String(KI >= K));
    await expectPlots(['critical']);
    await h.setInput('K_C', '2 MPa·√m');
    await expectSi({ safety_factor: 2e6 / KI });
    await h.setInput('l', 'abc');
    await expectInvalid('l');
  });
});
