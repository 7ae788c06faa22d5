// The formula panel's working (#26): with `work=1` in the URL or the "Show the working" switch,
// each formula shows the current values put in, and each line that gives a result is
// [data-working="<result id>"], ending with that result's value and unit as the results show it:
// the value its data-si holds, in the unit chosen, in the page's number format. It follows every
// input in the same frame, is kept by links, the share dialog and embeds, and says how results
// that no formula gives are obtained.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { harness, waitUntil } from './harness.mjs';

const h = harness();

/** The text of the first [data-working=id], whitespace collapsed (null if there is none). */
const working = (id) =>
  h.page.evaluate((id) => {
    const e = document.querySelector(`[data-working="${CSS.escape(id)}"]`);
    return e && e.checkVisibility() ? e.textContent.replace(/\s+/g, ' ').trim() : null;
  }, id);

/** An SI value as the page writes a result: four significant digits, plain decimals. */
function fourDigits(x, comma = false) {
  const e = Math.floor(Math.log10(Math.abs(x)));
  const text = Number(x.toPrecision(4)).toFixed(Math.max(0, 3 - e)).replace('-', '−');
  return comma ? text.replace('.', ',') : text;
}

describe('the working', () => {
  test('spring-impact with work=1: the line of F_max ends with the value data-si holds, in kN', async () => {
    await h.openCalc('spring-impact', 'work=1');
    assert.equal(await h.page.locator('input[data-work]').isChecked(), true, 'the switch is on');
    const si = await h.waitSi('F_max');
    const line = await working('F_max');
    assert.ok(line, 'a working line for F_max');
    assert.ok(line.endsWith(`= ${fourDigits(si / 1000)} kN`) || line.endsWith(`=${fourDigits(si / 1000)} kN`), line);
    // The inputs in the units of their fields.
    assert.ok(line.includes('10 km/h') && line.includes('500 N/mm') && line.includes('1000 kg'), line);
    // The result as the results table shows it.
    const shown = await h.page.evaluate(() => document.querySelector('[data-out="F_max"]').textContent.trim());
    assert.ok(line.endsWith(`${shown} kN`), `${line} / ${shown}`);

    // Another unit for the result: the working follows it.
    await h.page.locator('select[data-unit-out="F_max"]').selectOption('N');
    await h.settle();
    const inN = await working('F_max');
    assert.ok(inN.endsWith(`${fourDigits(si)} N`), inN);
  });

  test('typing a new k updates the working in the same frame', async () => {
    await h.openCalc('spring-impact', 'work=1');
    const before = await working('F_max');
    const { text, si } = await h.page.evaluate(
      () =>
        new Promise((resolve) => {
          const k = document.querySelector('[data-in="k"]');
          k.value = '400';
          k.dispatchEvent(new Event('input', { bubbles: true }));
          // The frame after the input: the working is already there.
          requestAnimationFrame(() =>
            resolve({
              text: document.querySelector('[data-working="F_max"]').textContent.replace(/\s+/g, ' ').trim(),
              si: parseFloat(document.querySelector('[data-out="F_max"]').getAttribute('data-si')),
            }),
          );
        }),
    );
    assert.notEqual(text, before);
    assert.ok(text.includes('400 N/mm'), text);
    assert.ok(text.endsWith(`${fourDigits(si / 1000)} kN`), `${text} / ${si}`);
    // Editing keeps work=1 in the link.
    await h.settle();
    assert.equal(h.query().get('work'), '1');
    assert.equal(h.query().get('k'), '400N/mm');
  });

  test('Czech writes the working with decimal commas', async () => {
    await h.openCalc('spring-impact', 'work=1&lang=cs&v0=2.5m/s');
    const si = await h.waitSi('F_max');
    const line = await working('F_max');
    assert.ok(line.endsWith(`${fourDigits(si / 1000, true)} kN`), line);
    assert.ok(line.includes('2,5 m/s'), line);
    // Equation numbers keep their point, as in the book; the numbers of the working do not.
    const all = await h.page.evaluate(() => [...document.querySelectorAll('.working')].map((w) => w.textContent).join(' '));
    assert.match(all, /\d,\d/);
    assert.doesNotMatch(all, /\d\.\d/, 'no decimal point in the Czech working');
    assert.match(await h.page.locator('label.work-switch').textContent(), /Ukázat dosazení/);
  });

  test('the switch shows and hides it, and the link and the share dialog keep it', async () => {
    await h.openCalc('spring-impact');
    assert.equal(await h.page.locator('[data-working]').count(), 0, 'hidden by default');
    await h.page.locator('input[data-work]').check();
    await waitUntil(() => working('F_max'), (t) => t !== null, { message: 'the working appears' });
    await h.settle();
    assert.equal(h.query().get('work'), '1', 'the switch writes work=1');
    await h.page.locator('[data-share-open]').click();
    const link = await h.page.locator('[data-share="link"]').inputValue();
    assert.equal(new URL(link).searchParams.get('work'), '1', link);
    const snippet = await h.page.locator('[data-share="snippet"]').inputValue();
    const src = new URL(snippet.match(/src="([^"]+)"/)[1].replaceAll('&amp;', '&'));
    assert.equal(src.searchParams.get('work'), '1', snippet);
    await h.page.keyboard.press('Escape');
    await h.page.locator('input[data-work]').uncheck();
    await waitUntil(() => h.page.locator('[data-working]').count(), (n) => n === 0, { message: 'hidden again' });
    await h.settle();
    assert.equal(h.query().get('work'), null);
  });

  test('an embed with show=formulas&work=1 shows the working', async () => {
    await h.openCalc('spring-impact', 'embed=1&show=formulas&work=1');
    assert.equal(await h.page.locator('.formulas').isVisible(), true);
    assert.equal(await h.page.locator('.inputs-column').isVisible(), false);
    for (const part of ['.results-copy', '.sweep', '.goal']) {
      assert.equal(await h.page.locator(part).isVisible(), false, `${part} is not part of show=formulas`);
    }
    const si = await h.page.evaluate(() => parseFloat(document.querySelector('[data-out="F_max"]').getAttribute('data-si')));
    const line = await working('F_max');
    assert.ok(line && line.endsWith(`${fourDigits(si / 1000)} kN`), line);
  });

  test('a result that no formula gives says how it is obtained', async () => {
    await h.openCalc('stopping', 'case=spring-quadratic&m=900&v0=4&k=300N/mm&R=1.5&work=1');
    const t = await h.waitSi('t_b');
    const line = await working('t_b');
    assert.ok(line.includes('R = 1.5 1/m') || line.includes('R=1.5 1/m'), line);
    assert.ok(line.endsWith(`${fourDigits(t * 1000)} ms`), line);
    const notes = await h.page.evaluate(() => [...document.querySelectorAll('.working-note')].map((n) => n.textContent));
    assert.ok(notes.some((n) => /Dormand–Prince/.test(n)), JSON.stringify(notes));
    assert.ok(notes.some((n) => /Lambert W/.test(n)), JSON.stringify(notes));
    const x = await h.readSi('x_b');
    assert.ok((await working('x_b')).endsWith(`${fourDigits(x * 1000)} mm`));
  });

  test('every calculator with its working shown fits a 1280 px window: no sideways scrolling', async () => {
    // A formula wider than its column scrolls within it (forced-vibration's made the page 1489 px wide).
    await h.open('');
    const ids = await h.page.evaluate(() => [...new Set([...document.querySelectorAll('[data-calc]')].map((a) => a.dataset.calc))]);
    assert.ok(ids.length >= 42, `calculators listed: ${ids.length}`);
    const wide = [];
    for (const id of ids) {
      await h.openCalc(id, 'work=1');
      await h.page.locator('.formulas').waitFor();
      const overflow = await h.page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
      if (overflow > 0) wide.push(`${id} (${overflow} px too wide)`);
    }
    assert.deepEqual(wide, []);
  });
});
