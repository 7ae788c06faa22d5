// Chapter 2 calculators (collisions): deep links, typing with units, invalid input, presets,
// plots, URL state. Reference values from hand calculation (g = 9.81 m/s²), tolerance 1e-3.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { harness, assertClose, waitUntil } from './harness.mjs';

const h = harness();

const CALCS = ['collision', 'restitution', 'oblique', 'hammer', 'ballistic-pendulum', 'spring-impact'];
const SPRING = 'm=1000&v0=10km/h&k=500N/mm'; // query of the spring-impact reference case
const SPRING_OUT = { F_max: 62113, a_max: 62.113, x_b: 0.124226, t_b: 0.0702481 };

async function expectSi(expected, rel = 1e-3) {
  for (const [id, v] of Object.entries(expected)) {
    const got = await h.waitSi(id);
    assertClose(got, v, rel, `[data-out="${id}"] data-si`, 1e-12);
  }
}

/** Assert input `id` is rejected: a role=alert message, and `dependents` show no number and no data-si. */
async function expectInvalid(id, dependents) {
  const msg = await waitUntil(() => h.errorText(id), (t) => t !== null, { message: `[role=alert][data-err="${id}"] message` });
  assert.ok(msg.length > 2, `readable message for ${id}: ${msg}`);
  for (const out of dependents) {
    assert.equal(await h.siAttr(out), null, `[data-out="${out}"] has no data-si while ${id} is invalid`);
    // (the output's own id may contain digits, e.g. v1f, if the element also holds its label)
    const text = ((await h.$out(out).textContent().catch(() => '')) ?? '').split(out).join('');
    assert.ok(!/\d/.test(text), `[data-out="${out}"] shows no number while ${id} is invalid: ${JSON.stringify(text)}`);
  }
  assert.deepEqual(await h.findNaN(), [], 'no NaN/undefined/Infinity on the page');
}

describe('deep links give the reference results', () => {
  test('spring-impact: m=1000 kg, v0=10 km/h, k=500 N/mm', async () => {
    await h.openCalc('spring-impact', SPRING);
    await expectSi(SPRING_OUT);
  });

  test('collision: equal masses, elastic: velocities swap', async () => {
    await h.openCalc('collision', 'm1=1&m2=1&v10=1&v20=0&e=1');
    await expectSi({ v2f: 1 });
    assertClose(await h.readSi('v1f'), 0, 0, 'v1f', 1e-12);
  });

  test('collision: massive second body (m2=inf) reflects the first', async () => {
    await h.openCalc('collision', 'm1=1&m2=inf&v10=1&v20=-1&e=1');
    await expectSi({ v1f: -3, v2f: -1 });
    const massive = h.page.locator('input[type=checkbox][data-massive="m2"]');
    assert.equal(await massive.count(), 1, 'a massive (∞) checkbox for m2');
    assert.ok(await massive.isChecked(), 'm2=inf ticks the massive checkbox');
    assert.deepEqual(await h.findNaN(), []);
  });

  test('collision: ticking "massive" gives the m2=inf result', async () => {
    await h.openCalc('collision', 'm1=1&m2=1&v10=1&v20=-1&e=1');
    await expectSi({ v1f: -1, v2f: 1 });
    await h.setMassive('m2', true);
    await waitUntil(() => h.readSi('v1f'), (v) => Math.abs(v + 3) < 1e-9, { message: 'v1f = -3 with a massive m2' });
    assert.equal(h.query().get('m2'), 'inf', 'URL says m2=inf');
    await h.setMassive('m2', false);
    await waitUntil(() => h.readSi('v1f'), (v) => Number.isFinite(v) && Math.abs(v + 3) > 1e-6, { message: 'finite m2 again' });
  });

  test('ballistic-pendulum: m1=10 g bullet, m2=10 kg, R=3 m, h=5 mm', async () => {
    await h.openCalc('ballistic-pendulum', 'm1=0.01&m2=10&R=3&h=0.005');
    await expectSi({ v10: 313.52, Ekin_bullet: 491.48 });
  });

  test('restitution: h0=1, hf=0.25 gives e=0.5', async () => {
    await h.openCalc('restitution', 'h0=1&hf=0.25');
    await expectSi({ e: 0.5 });
  });

  for (const id of CALCS) {
    test(`${id}: opens with defaults, all results finite, no NaN`, async () => {
      await h.openCalc(id);
      const outs = await h.outputs();
      const numeric = Object.entries(outs).filter(([, si]) => si !== null);
      assert.ok(numeric.length >= 1, `${id} has numeric results: ${JSON.stringify(outs)}`);
      for (const [out, si] of numeric) assert.ok(Number.isFinite(parseFloat(si)), `${id}.${out} data-si finite: ${si}`);
      assert.equal(await h.page.locator('[role="alert"][data-err]').filter({ hasText: /\S/ }).count(), 0, 'no error for the defaults');
      assert.deepEqual(await h.findNaN(), []);
      assert.ok((await h.page.locator('[data-in]').count()) >= 1, 'has inputs');
    });
  }
});

describe('typing into fields', () => {
  test('v0 = 50 km/h gives five times the force of 10 km/h', async () => {
    await h.openCalc('spring-impact', SPRING);
    const f10 = await h.waitSi('F_max');
    assertClose(f10, SPRING_OUT.F_max, 1e-3, 'F_max at 10 km/h');
    await h.setInput('v0', '50 km/h');
    const f50 = await h.waitSi('F_max', (v) => close5(v, f10));
    assertClose(f50, 5 * f10, 1e-9, 'F_max at 50 km/h');
    assertClose(await h.readSi('x_b'), 5 * SPRING_OUT.x_b, 1e-3, 'x_b at 50 km/h');
    assertClose(await h.readSi('t_b'), SPRING_OUT.t_b, 1e-3, 't_b does not depend on v0');
    assert.deepEqual(await h.findNaN(), []);
  });

  test('units typed into the field: k = 500000 N/m equals 500 N/mm', async () => {
    await h.openCalc('spring-impact', SPRING);
    await h.setInput('k', '500000 N/m');
    await expectSi(SPRING_OUT);
    await h.setInput('k', '1000 N/mm');
    await waitUntil(() => h.readSi('F_max'), (v) => Math.abs(v - Math.SQRT2 * SPRING_OUT.F_max) < 1e-3 * SPRING_OUT.F_max, {
      message: 'F_max grows by √2 with k = 1000 N/mm',
    });
  });

  for (const [field, bad, deps] of [
    ['k', '-5', ['F_max', 'a_max', 'x_b', 't_b']],
    ['k', '0', ['F_max', 'a_max', 'x_b', 't_b']],
    ['k', '', ['F_max', 'a_max', 'x_b', 't_b']],
    ['k', 'abc', ['F_max', 'a_max', 'x_b', 't_b']],
    ['m', '-5', ['F_max', 'a_max', 'x_b', 't_b']],
    ['m', 'abc', ['F_max', 'a_max', 'x_b', 't_b']],
  ]) {
    test(`invalid ${field} = ${JSON.stringify(bad)}: message, no numbers on dependent results, recovers`, async () => {
      await h.openCalc('spring-impact', SPRING);
      await expectSi(SPRING_OUT);
      await h.setInput(field, bad);
      await expectInvalid(field, deps);
      // and back to a valid value
      await h.setInput(field, field === 'k' ? '500 N/mm' : '1000 kg');
      await waitUntil(() => h.errorText(field), (t) => t === null, { message: `error for ${field} cleared` });
      await expectSi(SPRING_OUT);
    });
  }

  test('collision: invalid coefficient of restitution e = abc', async () => {
    await h.openCalc('collision', 'm1=1&m2=1&v10=1&v20=0&e=1');
    await h.setInput('e', 'abc');
    await expectInvalid('e', ['v1f', 'v2f']);
  });

  test('restitution: invalid h0 = 0', async () => {
    await h.openCalc('restitution', 'h0=1&hf=0.25');
    await h.setInput('h0', '0');
    await expectInvalid('h0', ['e']);
  });
});

describe('presets', () => {
  for (const id of CALCS) {
    test(`${id}: the first preset button changes the field values`, async (t) => {
      await h.openCalc(id);
      const presets = h.page.locator('button[data-preset]');
      if ((await presets.count()) === 0) return t.skip(`${id} has no presets`);
      // Make a field differ from any preset first, so the change is visible even if preset 1 = defaults.
      const firstText = await h.page.evaluate(
        () => [...document.querySelectorAll('input[data-in]')].find((e) => e.type !== 'checkbox' && !e.disabled)?.dataset.in ?? null,
      );
      if (firstText) await h.setInput(firstText, '7.777');
      const before = await h.values();
      const hist = await h.historyLength();
      await presets.first().click();
      await h.settle();
      const afterValues = await waitUntil(h.values, (v) => JSON.stringify(v) !== JSON.stringify(before), { message: 'field values change' });
      assert.notDeepEqual(afterValues, before);
      assert.ok((await h.historyLength()) > hist, 'choosing a preset pushes a history entry');
      assert.deepEqual(await h.findNaN(), []);
    });
  }
});

describe('plots', () => {
  for (const id of CALCS) {
    test(`${id}: every canvas is drawn (non-blank)`, async () => {
      await h.openCalc(id);
      const plots = await h.plots();
      if (id === 'spring-impact') assert.ok(plots.length >= 1, 'spring-impact has a plot');
      for (const p of plots) {
        const s = await h.canvasStats(p);
        assert.ok(s.width > 0 && s.height > 0, `${id}/${p} has a size: ${JSON.stringify(s)}`);
        assert.ok(await h.canvasDrawn(p), `${id}/${p} is not blank: ${JSON.stringify(s)}`);
      }
    });
  }

  test('spring-impact: plots redraw after an edit', async () => {
    await h.openCalc('spring-impact', SPRING);
    const plots = await h.plots();
    for (const p of plots) await h.canvasStats(p);
    const before = await h.drawCounts();
    await h.setInput('v0', '20 km/h');
    await h.waitRedrawn(plots, before, 'redrawn after the edit');
    const t = await h.page.evaluate(() => window.__impactsLastDraw);
    assert.ok(typeof t === 'number' && t > 0, `window.__impactsLastDraw set: ${t}`);
  });

  test('spring-impact: on a machine of eight cores the plot worker draws the plots, follows an edit, and the printout has them', async () => {
    // The worker is used where a core is free for it (src/ui/plot_worker.js); this machine may have two.
    await h.newPage();
    await h.page.addInitScript(() => Object.defineProperty(Navigator.prototype, 'hardwareConcurrency', { get: () => 8 }));
    await h.page.goto(h.url(`c=spring-impact&${SPRING}`), { waitUntil: 'load' });
    await h.waitForRoot();
    const plots = await h.plots();
    // A canvas handed to a worker (transferControlToOffscreen) gives the page no context of its own.
    const onPage = () =>
      h.page.evaluate(() =>
        [...document.querySelectorAll('canvas[data-plot]')].filter((c) => {
          try {
            return c.getContext('2d') !== null;
          } catch {
            return false;
          }
        }).length,
      );
    assert.equal(await onPage(), 0, 'no plot is drawn by the page itself');
    const picture = async (p) => {
      const s = await h.canvasStats(p);
      assert.ok(s.nonBackground > 500, `${p} drawn by the worker: ${JSON.stringify(s)}`);
      return s.nonBackground;
    };
    const first = await Promise.all(plots.map(picture));
    const before = await h.drawCounts();
    await h.setInput('k', '50 N/mm');
    await h.waitRedrawn(plots, before, 'redrawn by the worker after the edit');
    await h.settle();
    assert.equal(await h.page.evaluate(() => document.documentElement.hasAttribute('data-plots-pending')), false, 'nothing left to draw');
    const second = await Promise.all(plots.map(picture));
    assert.notDeepEqual(second, first, 'the softer spring shows other curves');
    // The printout takes the page as it stands after `beforeprint`: the page draws a copy of each plot for it.
    const beforePrint = await h.drawCounts();
    await h.page.pdf({ format: 'A4' });
    const printed = await h.drawCounts();
    for (const p of plots) assert.ok(printed[p] > beforePrint[p], `${p} drawn for the printout`);
    assert.equal(await h.page.locator('canvas.plot-print').count(), 0, 'the copies are gone after printing');
  });
});

describe('URL state', () => {
  test('typing updates the query in place, reload restores it', async () => {
    await h.openCalc('spring-impact', SPRING);
    const hist = await h.historyLength();
    await h.setInput('v0', '50 km/h');
    const v0 = await waitUntil(() => h.query().get('v0'), (v) => v !== null && v.includes('50'), { message: 'v0 in the URL' });
    assert.match(v0, /50/);
    assert.equal(await h.historyLength(), hist, 'editing does not push history entries (replaceState)');
    const f50 = await h.waitSi('F_max', (v) => Math.abs(v - 5 * SPRING_OUT.F_max) < 5e-3 * SPRING_OUT.F_max);
    await h.reload();
    assert.match(await h.value('v0'), /50/, 'field restored after reload');
    assertClose(await h.waitSi('F_max'), f50, 1e-9, 'result restored after reload');
  });

  test('the unit choice survives a reload', async () => {
    await h.openCalc('spring-impact', SPRING);
    const units = await h.page.locator('select[data-unit="v0"] option').evaluateAll((os) => os.map((o) => o.value));
    assert.ok(units.length >= 2, `several units for v0: ${units}`);
    const current = await h.page.locator('select[data-unit="v0"]').inputValue();
    const other = units.find((u) => u !== current);
    // Whether the app converts the number or keeps it is its choice; the state must survive a reload.
    await h.setUnit('v0', other);
    const changed = await h.waitSi('F_max');
    const text = await h.value('v0');
    await h.reload();
    assert.equal(await h.page.locator('select[data-unit="v0"]').inputValue(), other, 'unit restored');
    assert.equal(await h.value('v0'), text, 'number restored');
    assertClose(await h.waitSi('F_max'), changed, 1e-9, 'result restored');
  });
});

function close5(v, f10) {
  return Number.isFinite(v) && Math.abs(v - 5 * f10) <= 1e-6 * 5 * f10;
}
