// Explore: a sweep of any numeric input against chosen numeric results, by deep link, on any
// calculator; invalid ranges give a message instead of a plot; the sweep data downloads as CSV;
// the sweep parameters survive editing and are not reported as unknown.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import { harness, waitUntil } from './harness.mjs';

const h = harness();

async function sweepDrawn() {
  const stats = await h.canvasStats('sweep');
  assert.ok(stats.nonBackground > 200, `sweep canvas drawn (${stats.nonBackground} px)`);
  assert.deepEqual(await h.notices(), [], 'no notice about the sweep parameters');
  assert.deepEqual(await h.findNaN(), []);
}

const messages = () => h.page.locator('[data-sweep-message]').allInnerTexts();

describe('sweep', () => {
  test('by deep link beside a list input (hydraulic-damper); none where only lists exist (springs)', async () => {
    await h.openCalc('hydraulic-damper', 'x_rel=0.2,0.6&sweep=v0&sweep_from=0.5&sweep_to=3&sweep_out=F_b');
    await sweepDrawn();
    const inputs = await h.page.locator('[data-sweep-input] option').evaluateAll((os) => os.map((o) => o.value));
    assert.ok(inputs.includes('v0') && !inputs.includes('x_rel'), `a list input is not offered: ${inputs}`);
    await h.openCalc('springs', 'k_list=500,200&sweep=k_list');
    assert.equal(await h.page.locator('[data-sweep]').count(), 0, 'no sweep panel without a numeric input');
    assert.deepEqual(await h.notices(), []);
  });

  test('by deep link on three calculators', async () => {
    for (const q of [
      ['spring-impact', 'sweep=k&sweep_from=100N/mm&sweep_to=2000N/mm&sweep_scale=log&sweep_out=F_max'],
      ['stopping', 'case=spring-quadratic&sweep=R&sweep_from=0.1&sweep_to=10&sweep_scale=log&sweep_out=F_max,a_max'],
      ['stopping', 'case=spring&sweep=k&sweep_from=-100N/mm&sweep_to=1000N/mm&sweep_out=F_max,x_b'],
    ]) {
      await h.openCalc(...q);
      await sweepDrawn();
    }
    // The last sweep starts below the bounds of k: the page says where the valid range ends.
    const text = (await messages()).join(' ');
    assert.match(text, /k below \S+ N\/mm: /, text);
  });

  test('the sweep stays in the URL while editing and follows the inputs', async () => {
    await h.openCalc('stopping', 'case=spring-quadratic&sweep=R&sweep_from=0.1&sweep_to=10&sweep_scale=log&sweep_out=F_max');
    const before = (await h.canvasStats('sweep')).drawn;
    await h.setInput('m', '1500');
    await waitUntil(async () => (await h.canvasStats('sweep')).drawn, (n) => n > before, { message: 'sweep redrawn' });
    const url = new URL(h.page.url());
    assert.equal(url.searchParams.get('m'), '1500');
    assert.equal(url.searchParams.get('sweep'), 'R');
    assert.equal(url.searchParams.get('sweep_scale'), 'log');
    assert.equal(url.searchParams.get('sweep_out'), 'F_max');
    await h.reload();
    await sweepDrawn();
  });

  test('choosing an input in the panel draws a sweep and writes the URL', async () => {
    await h.openCalc('spring-impact');
    await h.page.locator('[data-sweep-input]').selectOption('k');
    await sweepDrawn();
    const url = new URL(h.page.url());
    assert.equal(url.searchParams.get('sweep'), 'k');
    assert.ok(url.searchParams.get('sweep_from'), 'from written');
  });

  test('invalid ranges give a message, not a plot', async () => {
    for (const [range, pattern] of [
      ['sweep_from=5&sweep_to=5', /same value/],
      ['sweep_from=-1&sweep_to=5&sweep_scale=log', /above zero/],
      ['sweep_from=abc&sweep_to=5', /from/i],
    ]) {
      await h.openCalc('stopping', `case=spring-quadratic&sweep=R&${range}&sweep_out=F_max`);
      await h.settle();
      const text = (await messages()).join(' ');
      assert.match(text, pattern, `${range}: ${text}`);
      assert.equal(await h.page.locator('canvas[data-plot="sweep"]').count(), 0, `${range}: no plot`);
      assert.deepEqual(await h.findNaN(), []);
    }
  });

  test('the sweep data downloads as CSV with quantities and units', async () => {
    await h.openCalc('stopping', 'case=spring-quadratic&sweep=R&sweep_from=0.1&sweep_to=10&sweep_out=F_max');
    await h.canvasStats('sweep');
    const [file] = await Promise.all([h.page.waitForEvent('download'), h.page.locator('[data-export-csv="sweep"]').click()]);
    assert.equal(file.suggestedFilename(), 'stopping-sweep.csv');
    const lines = fs.readFileSync(await file.path(), 'utf8').replace(/^\uFEFF/, '').trim().split('\n');
    assert.equal(lines[0], 'curve,R [1/m],F_max [N]');
    assert.ok(lines.length >= 200, `${lines.length} lines`);
    for (const line of lines.slice(1)) assert.ok(line.split(',').slice(1).every((v) => Number.isFinite(Number(v))), line);
  });
});

describe('scrub', () => {
  test('arrow keys step a field by its magnitude and the results follow', async () => {
    await h.openCalc('spring-impact', 'm=1000&v0=10km/h&k=500N/mm');
    const before = Number(await h.$out('F_max').getAttribute('data-si'));
    await h.$in('k').focus();
    await h.page.keyboard.press('ArrowUp');
    await h.settle();
    assert.equal(await h.value('k'), '510');
    await h.page.keyboard.press('Shift+ArrowDown');
    await h.settle();
    assert.equal(await h.value('k'), '400', 'rounded to the coarse step');
    const after = Number(await waitUntil(() => h.$out('F_max').getAttribute('data-si'), (v) => Number(v) !== before));
    // F_max = v0 √(k m).
    assert.ok(Math.abs(after / before - Math.sqrt(400 / 500)) < 1e-3, `${after} / ${before}`);
    assert.equal(new URL(h.page.url()).searchParams.get('k'), '400N/mm');
  });

  test('the slider moves a positive field over a logarithmic range', async () => {
    await h.openCalc('spring-impact', 'k=500N/mm');
    await h.page.locator('[data-scrub="k"]').evaluate((e) => {
      e.value = '1000';
      e.dispatchEvent(new Event('input', { bubbles: true }));
      e.dispatchEvent(new Event('change', { bubbles: true }));
    });
    await h.settle();
    assert.equal(await h.value('k'), '5000');
    assert.deepEqual(await h.findNaN(), []);
  });
});

describe('pins', () => {
  test('a pin keeps the curves, labelled by the inputs that differ, and survives reload', async () => {
    await h.openCalc('spring-impact', 'm=1000&v0=10km/h&k=500N/mm');
    await h.canvasStats('force');
    await h.page.locator('[data-pin="force"]').click();
    await h.setInput('k', '300');
    await h.settle();
    const labels = () => h.page.locator('figure:has(canvas[data-plot="force"]) [data-pinned]').allInnerTexts();
    assert.match((await labels()).join(' '), /k = 500 N\/mm/);
    await h.page.locator('[data-pin="force"]').click();
    await h.setInput('k', '800');
    await h.settle();
    assert.equal((await labels()).length, 2, 'two pins');
    const pins = new URL(h.page.url()).searchParams.getAll('pin');
    assert.equal(pins.length, 2, `pins in the URL: ${pins}`);
    await h.reload();
    await h.canvasStats('force');
    const after = (await labels()).join(' | ');
    assert.match(after, /k = 500 N\/mm/);
    assert.match(after, /k = 300 N\/mm/);
    assert.deepEqual(await h.notices(), []);
    await h.page.locator('figure:has(canvas[data-plot="force"]) [data-unpin="0"]').click();
    await h.settle();
    assert.equal(new URL(h.page.url()).searchParams.getAll('pin').length, 1, 'one pin left');
  });
});
