// The phone layout (390 × 844 CSS px): while the reader edits an input, the results it changes stay
// in view (the results are held at the bottom of the window until the page reaches them), the
// edited field is not hidden behind them, and the plots are one tap away. On a desktop window the
// two columns stay as they were.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { harness, waitUntil } from './harness.mjs';

const h = harness();
const PHONE = { width: 390, height: 844 };

/** Where things are, in the window's coordinates. */
const layout = () =>
  h.page.evaluate(() => {
    const box = (e) => {
      if (!e) return null;
      const r = e.getBoundingClientRect();
      return { top: Math.round(r.top), bottom: Math.round(r.bottom), left: Math.round(r.left), right: Math.round(r.right) };
    };
    const firstOut = [...document.querySelectorAll('[data-out]')].find((e) => e.checkVisibility());
    return {
      height: innerHeight,
      page: document.documentElement.scrollHeight,
      scrollY: Math.round(scrollY),
      focused: box(document.activeElement),
      firstOut: box(firstOut),
      firstOutId: firstOut?.dataset.out,
      firstOutSi: firstOut?.getAttribute('data-si'),
      results: box(document.querySelector('section.results')),
      inputs: box(document.querySelector('form.inputs')),
      plot: box(document.querySelector('canvas[data-plot]')),
      position: getComputedStyle(document.querySelector('section.results')).position,
    };
  });

for (const [calc, value] of [
  ['bar-impact', '200'],
  ['stopping', '1500'],
]) {
  describe(`${calc} on a phone`, () => {
    test('typing into the first input keeps the first result in view, updated', async (t) => {
      await h.openCalc(calc, '', { viewport: PHONE });
      const before = await layout();
      const first = h.page.locator('input[type=text][data-in]').first();
      await first.focus();
      await h.page.keyboard.press('ControlOrMeta+a');
      await h.page.keyboard.type(value);
      await h.settle();
      const after = await waitUntil(layout, (l) => l.firstOutSi !== before.firstOutSi, { message: 'the first result changes' });
      t.diagnostic(`${calc}: page ${after.page} px tall; first result ${after.firstOutId} at ${after.firstOut.top}–${after.firstOut.bottom} px, ` +
        `edited field at ${after.focused.top}–${after.focused.bottom} px, results box from ${after.results.top} px`);
      assert.ok(after.firstOut.top >= 0 && after.firstOut.bottom <= after.height, `the first result in view: ${JSON.stringify(after.firstOut)}`);
      assert.ok(after.focused.top >= 0 && after.focused.bottom <= after.results.top, `the edited field in view, above the results: ${JSON.stringify(after)}`);
      // Editing further down the form: the results follow.
      const inputs = h.page.locator('input[type=text][data-in]');
      const last = inputs.nth((await inputs.count()) - 1);
      await last.focus();
      const lower = await layout();
      assert.ok(lower.firstOut.top >= 0 && lower.firstOut.bottom <= lower.height, `the first result in view by the last field: ${JSON.stringify(lower)}`);
      assert.ok(lower.focused.bottom <= lower.results.top, 'the last field clear of the results');
    });

    test('the plots are one tap away', async () => {
      await h.openCalc(calc, '', { viewport: PHONE });
      await h.page.locator('[data-to-plots]').click();
      const at = await waitUntil(layout, (l) => l.plot && l.plot.top >= 0 && l.plot.top < l.height / 2, { message: 'the first plot near the top' });
      assert.ok(at.scrollY > 0);
    });

    test('a desktop window keeps the two columns', async () => {
      await h.openCalc(calc);
      const desk = await layout();
      assert.notEqual(desk.position, 'sticky', 'the results are not held on a desktop');
      assert.ok(desk.results.left >= desk.inputs.right, `results beside the inputs: ${JSON.stringify(desk)}`);
      assert.equal(await h.page.locator('[data-to-plots]').isVisible(), false, 'no button to the plots beside them');
    });
  });
}

// Every result with its value and unit menu inside the results box on a phone, in both
// languages (four columns beside each other made ring, absorber, modes, network … cut their
// unit menus off at the box's edge, to be reached only by scrolling the box sideways).
describe('the results on a phone', () => {
  for (const viewport of [PHONE, { width: 360, height: 740 }]) {
    test(`every calculator's results fit a ${viewport.width} px window`, async () => {
      const cut = {};
      // The language is chosen when the page loads; the app then goes from one calculator to the next itself.
      for (const lang of ['en', 'cs']) {
        await h.open(`lang=${lang}`, { viewport });
        const calculators = await h.page.evaluate(() => [...document.querySelectorAll('a[data-calc]')].map((a) => a.dataset.calc));
        assert.ok(calculators.length >= 40, `calculators on the index: ${calculators.length}`);
        for (const id of calculators) {
          await h.page.evaluate((url) => {
            history.pushState(null, '', url);
            dispatchEvent(new PopStateEvent('popstate'));
          }, h.url(`c=${id}&lang=${lang}`));
          await h.page.waitForSelector(`section[data-calculator="${id}"] [data-out]`, { state: 'attached' });
          await h.settle();
          const outside = await h.page.evaluate(() => {
            const box = document.querySelector('section.results');
            const edge = box.getBoundingClientRect().right - parseFloat(getComputedStyle(box).borderRightWidth);
            const parts = [...box.querySelectorAll('[data-out], select[data-unit-out]')].filter((e) => e.checkVisibility());
            return {
              wider: box.scrollWidth > box.clientWidth,
              parts: parts.filter((e) => e.getBoundingClientRect().right > edge + 0.5).map((e) => e.dataset.out ?? `unit of ${e.dataset.unitOut}`),
            };
          });
          if (outside.wider || outside.parts.length) cut[`${id} (${lang})`] = outside;
        }
      }
      assert.deepEqual(cut, {});
    });
  }
});
