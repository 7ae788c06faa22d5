// Accessibility checked by an outside engine: axe-core (harness h.axe(): the rules of WCAG 2.1 A
// and AA and axe's best practices, none left out) on the index, every calculator, the corrections
// page and embedded calculators, in both languages, and on some states a first look does not
// show (invalid inputs, a sweep with its messages, the share dialog, the phone layout). Any
// violation fails the test, listed with its rule, its help and the elements it found.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { harness } from './harness.mjs';

const h = harness();

/** "rule (impact): help — target; target" lines, one per violation. */
const report = (violations) =>
  violations.map((v) => `${v.id} (${v.impact}): ${v.help} — ${v.nodes.slice(0, 4).map((n) => n.target).join('; ')}`);

/**
 * Loads `query` in the page already open (or a new one) and returns axe's report of it. `root`:
 * the app goes there itself (a step of its history, as Back does), without loading the page, its
 * module and axe anew; the selector of the page it shows then.
 */
async function check(query, { fresh = false, viewport, root } = {}) {
  if (fresh || !h.page) await h.open(query, viewport ? { viewport } : {});
  else if (root) {
    await h.page.evaluate((url) => {
      history.pushState(null, '', url);
      dispatchEvent(new PopStateEvent('popstate'));
    }, h.url(query));
    await h.page.waitForSelector(root, { state: 'attached' });
    await h.settle();
  } else {
    await h.page.goto(h.url(query), { waitUntil: 'load' });
    await h.waitForRoot();
  }
  return report(await h.axe());
}

let calculators = [];

for (const lang of ['en', 'cs']) {
  describe(`axe-core, ${lang}`, () => {
    test(`the index and the corrections page (${lang})`, async () => {
      const found = { index: await check(`lang=${lang}`, { fresh: true }) };
      // The engine is live: an image without a text alternative, put on the page, is found.
      await h.page.evaluate(() => document.querySelector('main').append(Object.assign(document.createElement('img'), { id: 'axe-probe', src: 'data:,' })));
      assert.ok((await h.axe()).some((v) => v.id === 'image-alt' && v.nodes.some((n) => n.target === '#axe-probe')), 'axe finds a planted violation');
      await h.page.evaluate(() => document.getElementById('axe-probe').remove());
      calculators = await h.page.evaluate(() => [...document.querySelectorAll('a[data-calc]')].map((a) => a.dataset.calc));
      assert.ok(calculators.length >= 40, `calculators on the index: ${calculators.length}`);
      found.corrections = await check(`page=corrections&lang=${lang}`);
      found['corrections#A4'] = await check(`page=corrections&lang=${lang}#A4`);
      assert.deepEqual(Object.fromEntries(Object.entries(found).filter(([, v]) => v.length)), {});
    });

    test(`every calculator (${lang})`, async () => {
      assert.ok(calculators.length >= 40, 'the index test ran first');
      const found = {};
      for (const id of calculators) {
        const violations = await check(`c=${id}&lang=${lang}`, { fresh: id === calculators[0], root: `section[data-calculator="${id}"]` });
        if (violations.length) found[id] = violations;
      }
      assert.deepEqual(found, {});
    });

    test(`embedded calculators (${lang})`, async () => {
      const found = {};
      for (const query of [
        'c=collision&m1=1&m2=1&v10=1&v20=0&e=1&embed=1&show=inputs,results',
        'c=bar-impact&embed=1',
        'c=stopping&embed=1&show=plots',
      ]) {
        const violations = await check(`${query}&lang=${lang}`, { fresh: !Object.keys(found).length && query.startsWith('c=collision') });
        if (violations.length) found[query] = violations;
      }
      assert.deepEqual(found, {});
    });

    test(`states beyond the first look (${lang})`, async () => {
      const found = {};
      const note = (what, violations) => {
        if (violations.length) found[what] = violations;
      };
      // Invalid inputs: the messages beside the fields and above the results.
      note('invalid input', await check(`c=spring-impact&k=-1&lang=${lang}`, { fresh: true }));
      note('a row that is no variable', await check(`c=buckingham&vars=NaN:m,v:m/s&lang=${lang}`));
      // A sweep that reaches beyond the valid range, with its messages.
      note('sweep', await check(`c=stopping&case=spring-quadratic&sweep=R&sweep_from=0.1&sweep_to=1e9&sweep_scale=log&sweep_out=F_max,x_b&lang=${lang}`));
      // The share dialog, open.
      await h.page.goto(h.url(`c=restitution&lang=${lang}`), { waitUntil: 'load' });
      await h.waitForRoot();
      await h.page.locator('[data-share-open]').click();
      await h.page.locator('dialog.share-dialog').waitFor({ state: 'visible' });
      note('share dialog', report(await h.axe()));
      // A plot's data table, shown.
      await h.page.keyboard.press('Escape');
      const table = h.page.locator('[data-plot-table-toggle]').first();
      if (await table.count()) {
        await table.click();
        await h.settle();
        note('data table', report(await h.axe()));
      }
      // The phone layout: the results held at the bottom of the window, scrolling in their box.
      const phone = { width: 390, height: 844 };
      note('phone: bar-impact', await check(`c=bar-impact&lang=${lang}`, { fresh: true, viewport: phone }));
      note('phone: stopping', await check(`c=stopping&lang=${lang}`));
      note('phone: corrections', await check(`page=corrections&lang=${lang}`));
      note('phone: index', await check(`lang=${lang}`));
      assert.deepEqual(found, {});
    });
  });
}
