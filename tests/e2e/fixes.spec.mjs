// Small defects a first-time reader met: the full-calculator link of an embed is the calculator's
// link with its state (copyable, openable in a new tab); a count (forces, absorbers, round trips)
// offers no unit and takes no %; a bad row of a dimensional analysis says so once; the unit of
// mass-normalised mode shapes is written as a reader expects.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { harness, waitUntil } from './harness.mjs';

const h = harness();

const fullLink = async () => {
  const href = await h.page.locator('a[data-full-link]').getAttribute('href');
  return new URL(href, h.page.url());
};

describe('small defects', () => {
  test('an embed links to its full calculator by the link of its state', async () => {
    await h.open('c=restitution&h0=1&hf=0.25&embed=1&show=inputs,results&lang=cs');
    let url = await fullLink();
    assert.equal(url.pathname, new URL(h.page.url()).pathname, 'the same page');
    assert.equal(url.searchParams.get('c'), 'restitution');
    assert.equal(url.searchParams.get('hf'), '0.25');
    assert.equal(url.searchParams.get('lang'), 'cs');
    assert.equal(url.searchParams.get('embed'), null);
    assert.equal(url.searchParams.get('show'), null);
    await h.setInput('hf', '0,36');
    url = await waitUntil(fullLink, (u) => u.searchParams.get('hf') === '0.36', { message: 'the link follows the edit' });
    assert.equal(url.searchParams.get('c'), 'restitution');
    // It lies inside the page's main landmark.
    assert.equal(await h.page.locator('main a[data-full-link]').count(), 1);
  });

  for (const [calc, id] of [
    ['ring', 'n'],
    ['bar-impact', 'window'],
    ['shock-absorber-sizing', 'count'],
  ]) {
    test(`${calc}: the count ${id} has no unit and takes no %`, async () => {
      await h.openCalc(calc);
      assert.equal(await h.page.locator(`select[data-unit="${id}"]`).count(), 0, 'no unit picker');
      await h.setInput(id, '200 %');
      assert.ok(await h.errorText(id), 'a percentage of a count is refused');
      await h.setInput(id, '3');
      assert.equal(await h.errorText(id), null);
    });
  }

  for (const calc of ['buckingham', 'homogeneity']) {
    test(`${calc}: a bad row says so once, beside the rows`, async () => {
      await h.openCalc(calc);
      await h.page.locator('[data-rows] [data-row="0"] input[data-cell="1"]').fill('NaN');
      await h.settle();
      const message = await waitUntil(() => h.errorText('vars'), Boolean, { message: 'the message beside the rows' });
      const times = await h.page.evaluate((m) => [...document.querySelectorAll('p')].filter((p) => p.checkVisibility() && p.textContent.trim() === m).length, message);
      assert.equal(times, 1, `"${message}" shown once`);
    });
  }

  for (const calc of ['modes', 'network']) {
    test(`${calc}: the unit of mass-normalised shapes reads kg^(−1/2)`, async () => {
      await h.openCalc(calc);
      const text = await h.page.locator('section.results').innerText();
      assert.ok(!text.includes('½'), text);
      assert.ok(text.includes('kg^(−1/2)'));
    });
  }
});
