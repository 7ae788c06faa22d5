// Design by target: by deep link, the values of an input where a result meets a target
// ([data-goal-root][data-si]) and the intervals where an inequality holds
// ([data-goal-interval][data-from-si][data-to-si]), against closed forms; applying a value
// updates the inputs, the results and the URL; a bad link gets a message ([data-goal-message],
// role=alert), never a blank panel; Czech writes decimal commas in the panel.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { harness, assertClose, waitUntil } from './harness.mjs';

const h = harness();
const G = 9.80665;

const roots = () =>
  h.page.locator('[data-goal-root]').evaluateAll((es) => es.map((e) => parseFloat(e.getAttribute('data-si'))));
const intervals = () =>
  h.page
    .locator('[data-goal-interval]')
    .evaluateAll((es) => es.map((e) => [parseFloat(e.getAttribute('data-from-si')), parseFloat(e.getAttribute('data-to-si'))]));
const message = async () => (await h.page.locator('[data-goal-message][role="alert"]').allInnerTexts()).join(' ');
const panelText = () => h.page.locator('[data-goal]').innerText();

async function clean() {
  assert.deepEqual(await h.notices(), [], 'no notice about the goal parameters');
  assert.deepEqual(await h.findNaN(), []);
}

describe('design by target', () => {
  test('spring-impact: the stiffness for a_max = 10 g, and where x_b ≤ 100 mm', async () => {
    // a_max = v0 √(k/m) (m = 1000 kg, v0 = 10 km/h): k = m (a_max/v0)².
    const [m, v0] = [1000, 10 / 3.6];
    await h.openCalc('spring-impact', 'goal=a_max&goal_target=10g&goal_vary=k');
    const found = await waitUntil(roots, (r) => r.length > 0, { message: 'a value found' });
    assert.equal(found.length, 1, `${found}`);
    assertClose(found[0], m * ((10 * G) / v0) ** 2, 1e-8, 'k');
    // The target is written as it was typed, in g.
    assert.match(await panelText(), /a_max = 10\.00 g₀ at:/);
    await h.canvasDrawn('goal');
    await clean();
    await h.screenshot('design-spring-impact');
    // x_b = v0 √(m/k) ≤ 0.1 m for k ≥ m v0²/L², up to the end of the range.
    await h.openCalc('spring-impact', 'goal=x_b&goal_target=100mm&goal_op=le&goal_vary=k&goal_from=50N/mm&goal_to=5000N/mm&goal_scale=log');
    const got = await waitUntil(intervals, (r) => r.length > 0, { message: 'an interval found' });
    assert.equal(got.length, 1, JSON.stringify(got));
    assertClose(got[0][0], (m * v0 * v0) / 0.01, 1e-8, 'from');
    assertClose(got[0][1], 5e6, 1e-12, 'to');
    await clean();
  });

  test('forced-vibration: both Ω where ξ = 2, once below and once above resonance', async () => {
    // ξ = 1/√((1 − η²)² + (2δη)²) = 2: η² = p ± √(p² − 3/4), p = 1 − 2δ².
    const [m, k, b] = [100, 100e3, 632.5];
    const omega = Math.sqrt(k / m);
    const delta = b / (2 * Math.sqrt(k * m));
    const p = 1 - 2 * delta * delta;
    const want = [-1, 1].map((s) => omega * Math.sqrt(p + s * Math.sqrt(p * p - 0.75)));
    await h.openCalc('forced-vibration', 'goal=xi&goal_target=2&goal_vary=Omega');
    const found = await waitUntil(roots, (r) => r.length > 1, { message: 'two values found' });
    assert.equal(found.length, 2, `${found}`);
    found.forEach((x, i) => assertClose(x, want[i], 1e-8, `Ω${i + 1}`));
    await clean();
  });

  test('collision: the e that dissipates W = 0.1 J, applied to the inputs, results and URL', async () => {
    // W = ½ μ (1 − e²) (v10 − v20)², μ = 0.5 kg, v10 − v20 = 1 m/s.
    await h.openCalc('collision', 'goal=W&goal_target=0.1J&goal_vary=e');
    const found = await waitUntil(roots, (r) => r.length > 0, { message: 'a value found' });
    assert.equal(found.length, 1);
    assertClose(found[0], Math.sqrt(1 - (2 * 0.1) / 0.5), 1e-8, 'e');
    await h.page.locator('button[data-goal-apply]').first().click();
    await waitUntil(() => h.readSi('W'), (w) => Math.abs(w - 0.1) < 1e-6, { message: 'W follows' });
    assertClose(parseFloat(await h.value('e')), found[0], 1e-8, 'e in its field');
    await waitUntil(() => h.query().get('e'), (e) => e && Math.abs(parseFloat(e) - found[0]) < 1e-8, { message: 'e in the URL' });
    assert.equal(h.query().get('goal'), 'W', 'the goal stays in the URL');
    await clean();
  });

  test('a jump is reported, not a root (shaft whirl through the critical speed)', async () => {
    await h.openCalc('shaft', 'goal=delta&goal_target=1mm&goal_vary=Omega');
    const found = await waitUntil(roots, (r) => r.length > 0, { message: 'a value found' });
    assert.equal(found.length, 1, `${found}`);
    assert.match(await panelText(), /jumps from/);
    await clean();
  });

  test('no value in the range says where the result is least and greatest', async () => {
    await h.openCalc('spring-impact', 'goal=a_max&goal_target=1000g&goal_vary=k&goal_from=50N/mm&goal_to=5000N/mm');
    const text = await waitUntil(message, (t) => t.length > 0, { message: 'a message' });
    assert.match(text, /least, [\d.]+ m\/s², at k = 50(\.0+)? N\/mm, and greatest, [\d.]+ m\/s², at k = 5\s?000 N\/mm/, text);
    assert.equal(await h.page.locator('[data-goal-root]').count(), 0);
    await clean();
  });

  test('a bad link gets a message, never a blank panel', async () => {
    for (const [query, pattern] of [
      ['goal=a_max&goal_target=abc&goal_vary=k', /Target/],
      ['goal=a_max&goal_target=10mm&goal_vary=k', /Target/],
      ['goal=nope&goal_target=1&goal_vary=k', /nope is not a result/i],
      ['goal=a_max&goal_target=10g&goal_vary=nope', /nope is not an input/i],
      ['goal=a_max&goal_target=10g&goal_vary=k&goal_from=500N/mm&goal_to=500N/mm', /range is empty/i],
      ['goal=a_max&goal_target=10g&goal_vary=k&goal_from=-5&goal_to=5&goal_scale=log', /range|above zero/i],
      ['goal=a_max&goal_target=10g&goal_vary=k&goal_op=lt', /goal_op=lt/],
    ]) {
      await h.openCalc('spring-impact', query);
      const text = await waitUntil(message, (t) => t.length > 0, { message: `a message for ${query}` });
      assert.match(text, pattern, `${query}: ${text}`);
      assert.equal(await h.page.locator('[data-goal-root]').count(), 0, query);
      assert.deepEqual(await h.findNaN(), [], query);
    }
  });

  test('Czech writes decimal commas in the panel', async () => {
    await h.openCalc('collision', 'goal=W&goal_target=0.1J&goal_vary=e&lang=cs');
    await waitUntil(roots, (r) => r.length > 0, { message: 'a value found' });
    const text = await panelText();
    assert.match(text, /e = 0,77/, text);
    assert.doesNotMatch(text, /\d\.\d/, text);
    assert.match(await h.page.locator('[data-goal-target]').inputValue(), /^0,1 ?J$/);
    await clean();
  });
});
