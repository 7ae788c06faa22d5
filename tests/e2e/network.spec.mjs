// The network of masses, springs and dampers (Sec. 7.12): a deep link read back through
// data-si of omegas, X and phase against the closed forms of two masses; the plots drawn; the
// row editor of the connection lists (rows added, edited, removed, the URL following, a decimal
// comma in Czech); the Ω cursor dragged; bad links and bad lists named at their fields.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { harness, assertClose, waitUntil } from './harness.mjs';

const h = harness();

const PLOTS = ['response', 'phase', 'shapes'];
const listSi = async (id) => (await h.siAttr(id)).split(',').map(Number);
const rows = (id) => h.page.locator(`[data-rows="${id}"] [data-row]`);

/** Complex numbers as [re, im]. */
const mul = (a, b) => [a[0] * b[0] - a[1] * b[1], a[0] * b[1] + a[1] * b[0]];
const div = (a, b) => {
  const d = b[0] * b[0] + b[1] * b[1];
  return [(a[0] * b[0] + a[1] * b[1]) / d, (a[1] * b[0] - a[0] * b[1]) / d];
};
const abs = (a) => Math.hypot(a[0], a[1]);
const lag = (a) => {
  const l = (((-Math.atan2(a[1], a[0])) % (2 * Math.PI)) + 2 * Math.PI) % (2 * Math.PI);
  return l >= 2 * Math.PI ? 0 : l;
};

/** Two masses, m₁ on k₁ to the ground, m₂ on k₂ and b₂ to m₁, F₀ sin Ωt on m₁ (7.61–7.67). */
function twoMasses(m1, k1, m2, k2, b2, f0, w) {
  const z2 = [k2 - m2 * w * w, w * b2];
  const z1 = [k1 + k2 - m1 * w * w, w * b2];
  const c = [k2, w * b2];
  const cc = mul(c, c);
  const z = mul(z1, z2);
  const det = [z[0] - cc[0], z[1] - cc[1]];
  const x1 = div([f0 * z2[0], f0 * z2[1]], det);
  const x2 = div([f0 * c[0], f0 * c[1]], det);
  const a = (k1 + k2) / m1, b = k2 / m1, cq = k2 / m2;
  const half = (a + cq) / 2;
  const hi = half + Math.sqrt(half * half - cq * (a - b));
  return { omegas: [Math.sqrt((cq * (a - b)) / hi), Math.sqrt(hi)], x: [x1, x2] };
}

async function expectPlotsDrawn() {
  assert.deepEqual((await h.plots()).sort(), [...PLOTS].sort(), 'plots on the page');
  for (const id of PLOTS) assert.ok(await h.canvasDrawn(id), `canvas ${id} drawn`);
}

describe('network', () => {
  test('deep link: two masses with a damped absorber give ω, |X| and the lags of (7.61–7.67)', async () => {
    await h.openCalc(
      'network',
      'masses=1000,100&springs=0-1:1000kN/m,1-2:82.64kN/m&dampers=1-2:1061&F0=300&at=1&Omega=28.75',
    );
    const want = twoMasses(1000, 1e6, 100, 82640, 1061, 300, 28.75);
    await h.waitSi('omegas', (v) => Number.isFinite(v));
    const omegas = await listSi('omegas');
    omegas.forEach((w, i) => assertClose(w, want.omegas[i], 1e-9, `ω${i + 1}`));
    const x = await listSi('X');
    const phase = await listSi('phase');
    x.forEach((v, i) => assertClose(v, abs(want.x[i]), 1e-9, `|X${i + 1}|`));
    phase.forEach((v, i) => assertClose(v, lag(want.x[i]), 1e-9, `ψ${i + 1}`));
    assert.equal(await h.readValue('damping'), 'not-proportional');
    await expectPlotsDrawn();
    assert.deepEqual(await h.findNaN(), []);
  });

  test('the car on two axles and a free pair of wagons (ω = 0) from their presets', async () => {
    await h.openCalc('network');
    await h.page.locator('[data-preset="car"]').click();
    await h.settle();
    await waitUntil(() => h.siAttr('X'), (v) => v !== null && v.split(',').length === 3, { message: 'three amplitudes' });
    assert.equal(h.query().get('at'), '2');
    assert.equal(await h.value('axes'), 'log');
    await expectPlotsDrawn();
    await h.page.locator('[data-preset="two-wagons"]').click();
    await h.settle();
    await waitUntil(() => h.readSi('rigid'), (v) => v === 1, { message: 'one rigid-body mode' });
    assert.equal((await listSi('omegas'))[0], 0, 'ω₁ = 0 shown as it is');
    assert.ok((await h.page.locator('[data-note="network.note.rigid"]').count()) === 1);
    assertClose((await listSi('omegas'))[1], Math.sqrt(2e6 * (1 / 2e4 + 1 / 3e4)), 1e-9, 'ω₂');
  });

  test('row editor: a damper added and a spring edited and removed, the URL follows', async () => {
    await h.openCalc('network');
    await h.waitSi('X', (v) => Number.isFinite(v));
    assert.equal(await rows('springs').count(), 2, 'one row per spring');
    assert.equal(await rows('springs').nth(1).locator('[data-cell="0"]').inputValue(), '1-2');
    assert.equal(await rows('springs').nth(1).locator('[data-cell="1"]').inputValue(), '100 kN/m');
    // The default has no damper: one empty row to fill.
    await h.page.locator('[data-add-row="dampers"]').click();
    const damper = rows('dampers').last();
    await damper.locator('[data-cell="0"]').fill('1-2');
    await damper.locator('[data-cell="1"]').fill('1061');
    await h.settle();
    await waitUntil(() => h.readValue('damping'), (v) => v === 'not-proportional', { message: 'the damper counts' });
    assert.equal(h.query().get('dampers'), '1-2:1061');
    const want = twoMasses(1000, 1e6, 100, 1e5, 1061, 300, 31.6227766);
    await waitUntil(() => listSi('X'), (x) => Math.abs(x[0] - abs(want.x[0])) < 1e-9 * abs(want.x[0]), { message: '|X₁| with the damper' });
    // Edit the absorber spring in place.
    await rows('springs').nth(1).locator('[data-cell="1"]').fill('82.64 kN/m');
    await h.settle();
    assert.equal(h.query().get('springs'), '0-1:1000 kN/m,1-2:82.64 kN/m');
    // Without the spring of mass 2, nothing holds it: the message says so at the springs.
    await rows('springs').nth(1).locator('[data-remove-row]').click();
    await h.settle();
    const message = await waitUntil(() => h.errorText('springs'), (t) => t !== null, { message: 'alert on springs' });
    assert.match(message, /\b2\b/);
    assert.equal(await h.siAttr('X'), null, 'no results without a valid network');
    await h.reload();
    assert.equal(await rows('springs').count(), 1, 'the rows come back from the URL');
  });

  test('Czech: a decimal comma in the cells and ; between rows, a point and , in the link', async () => {
    await h.openCalc('network', 'masses=1,1&springs=0-1:1000.5,1-2:500&lang=cs');
    await h.waitSi('omegas', (v) => Number.isFinite(v));
    assert.equal(await h.value('springs'), '0-1:1000,5; 1-2:500');
    assert.equal(await rows('springs').count(), 2);
    await rows('springs').nth(1).locator('[data-cell="1"]').fill('2,5 kN/m');
    await h.settle();
    assert.equal(h.query().get('springs'), '0-1:1000.5,1-2:2.5 kN/m');
    const omegas = await waitUntil(() => listSi('omegas'), (w) => w[1] > 70, { message: 'the stiffer spring counts' });
    // ω² of 0-1-2 with k₁ = 1000.5, k₂ = 2500, m = 1: the roots of λ² − (k₁ + 2k₂)λ + k₁k₂ = 0.
    const [k1, k2] = [1000.5, 2500];
    const s = k1 + 2 * k2;
    const root = Math.sqrt(s * s - 4 * k1 * k2);
    assertClose(omegas[1], Math.sqrt((s + root) / 2), 1e-9, 'ω₂');
  });

  test('dragging on the response plot sets Ω', async () => {
    await h.openCalc('network', 'Omega=20');
    await h.waitSi('X', (v) => Number.isFinite(v));
    const canvas = h.page.locator('canvas[data-plot="response"]');
    await canvas.scrollIntoViewIfNeeded();
    const box = await canvas.boundingBox();
    const y = box.y + box.height / 2;
    await h.page.mouse.move(box.x + box.width * 0.3, y);
    await h.page.mouse.down();
    await h.page.mouse.move(box.x + box.width * 0.6, y, { steps: 4 });
    await h.page.mouse.up();
    await h.settle();
    const text = await waitUntil(() => h.value('Omega'), (v) => v !== '20', { message: 'Ω changed by dragging' });
    assert.ok(parseFloat(text) > 20, `dragging right raises Ω: ${text}`);
    assert.ok(h.query().get('Omega')?.startsWith(text), 'the dragged Ω is in the URL');
  });

  test('bad links and bad lists: messages at the fields or in a notice, never NaN', async () => {
    await h.openCalc('network', 'masses=1,1&springs=0-1:100,1-3:100');
    let message = await waitUntil(() => h.errorText('springs'), (t) => t !== null, { message: 'unknown mass' });
    assert.match(message, /\b3\b/);
    await h.openCalc('network', 'masses=1,1&springs=0-1:100,1-2:100,2-1:50');
    message = await waitUntil(() => h.errorText('springs'), (t) => t !== null, { message: 'duplicate' });
    assert.match(message, /150(\.0)? N\/m/, 'says what they would add up to');
    await h.openCalc('network', 'masses=1,1&springs=0-1:100,1-2:100&at=3');
    await waitUntil(() => h.errorText('at'), (t) => t !== null, { message: 'at out of range' });
    await h.openCalc('network', 'masses=1,1&springs=0-1:100,2-2:5');
    await waitUntil(() => h.errorText('springs'), (t) => t !== null, { message: 'a spring from a mass to itself' });
    await h.openCalc('network', 'masses=1,-2&at=x');
    const said = (n) => n.join(' ');
    await waitUntil(h.notices, (n) => /masses/.test(said(n)) && /\bat\b/.test(said(n)), { message: 'notices for masses and at' });
    assert.deepEqual(await h.findNaN(), []);
  });
});
