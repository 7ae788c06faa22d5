// Czech interface: lang= deep links, <html lang>, the EN | CS switch, the browser's
// language, decimal comma in results and typed input (links keep the decimal point).
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import { harness, assertClose, waitUntil } from './harness.mjs';

const h = harness();

const SPRING = 'm=1000&v0=10km/h&k=500N/mm';

const htmlLang = () => h.page.evaluate(() => document.documentElement.lang);
const label = (calc, id) => h.page.locator(`label[for="in-${calc}-${id}"] .name`).textContent();
const outText = async (id) => (await h.$out(id).textContent()) ?? '';

describe('Czech deep link', () => {
  test('lang=cs shows Czech labels, <html lang="cs"> and no notice about lang', async () => {
    await h.openCalc('spring-impact', `${SPRING}&lang=cs`);
    assert.equal(await htmlLang(), 'cs');
    assert.equal(await label('spring-impact', 'm'), 'hmotnost tělesa');
    assert.match(await h.page.locator('main').textContent(), /Vstupy/);
    assert.deepEqual(await h.notices(), [], 'lang is not reported as an unknown parameter');
    assert.deepEqual(await h.findNaN(), []);
  });

  test('a result is shown with a decimal comma; data-si stays a plain number', async () => {
    await h.openCalc('spring-impact', `${SPRING}&lang=cs`);
    assertClose(await h.waitSi('x_b'), 0.124226, 1e-3, 'x_b');
    const text = await outText('x_b');
    assert.match(text, /124,2/, `x_b shown as ${JSON.stringify(text)}`);
    assert.doesNotMatch(text, /124\.2/);
  });

  test('typing 0,5 in a Czech field is read as one half; the link keeps 0.5', async () => {
    await h.openCalc('collision', 'm1=1&m2=1&v10=1&v20=0&e=1&lang=cs');
    await h.setInput('e', '0,5');
    await waitUntil(async () => close(await h.readSi('v2f'), 0.75), Boolean, { message: 'v2f = 0.75 after e = 0,5' });
    assertClose(await h.readSi('v1f'), 0.25, 1e-6, 'v1f');
    await waitUntil(() => h.query().get('e'), (v) => v === '0.5', { message: 'URL holds e=0.5' });
    assert.equal(h.query().get('lang'), 'cs', 'editing keeps lang=cs in the URL');
  });

  test('a Czech list is separated by ; and a comma is a decimal mark', async () => {
    await h.openCalc('springs', 'k_list=500N/mm,200N/mm&arrangement=series&lang=cs');
    assertClose(await h.waitSi('k'), 1 / (1 / 5e5 + 1 / 2e5), 1e-6, 'series k from the link');
    assert.match(await h.value('k_list'), /;/, 'a list from the link is shown with ; in Czech');
    await h.setInput('k_list', '0,5 N/mm; 0,2 N/mm');
    await waitUntil(async () => close(await h.readSi('k'), 1 / (1 / 500 + 1 / 200)), Boolean, { message: 'k from 0,5; 0,2 N/mm' });
    await waitUntil(() => h.query().get('k_list'), (v) => v === '500,200', {
      message: 'the link writes the list in SI, comma-separated',
    });
    assert.equal(await h.value('k_list'), '0,5 N/mm; 0,2 N/mm', 'the typed text is kept');
  });
});

describe('choosing the language', () => {
  test('the EN | CS switch changes the language and the URL, keeping the state', async () => {
    await h.openCalc('spring-impact', SPRING);
    assert.equal(await htmlLang(), 'en');
    assert.equal(await label('spring-impact', 'm'), 'mass of the body');
    await h.page.locator('[data-lang="cs"]').click();
    await h.page.waitForURL(/lang=cs/);
    await h.waitForRoot();
    assert.equal(await htmlLang(), 'cs');
    assert.equal(await label('spring-impact', 'm'), 'hmotnost tělesa');
    assert.equal(h.query().get('m'), '1000', 'the calculator state survives the switch');
    assertClose(await h.waitSi('x_b'), 0.124226, 1e-3, 'x_b');
    await h.page.locator('[data-lang="en"]').click();
    await h.page.waitForURL(/lang=en/);
    await h.waitForRoot();
    assert.equal(await htmlLang(), 'en');
    assert.equal(await label('spring-impact', 'm'), 'mass of the body');
  });

  test('a Czech browser gets Czech without lang=', async () => {
    await h.open('c=spring-impact', { locale: 'cs-CZ' });
    assert.equal(await htmlLang(), 'cs');
    assert.equal(await label('spring-impact', 'm'), 'hmotnost tělesa');
  });

  test('an English deep link stays English in a Czech browser, also after navigating', async () => {
    await h.open('c=spring-impact&lang=en', { locale: 'cs-CZ' });
    assert.equal(await htmlLang(), 'en');
    assert.equal(await label('spring-impact', 'm'), 'mass of the body');
    await h.page.locator('a.brand').click();
    await h.page.waitForSelector('[data-index]');
    assert.equal(h.query().get('lang'), 'en', 'the index link keeps lang=en');
  });

  test('the Czech index and a plot draw', async () => {
    await h.open('lang=cs');
    assert.match(await h.page.locator('body').textContent(), /Rázy a kmitání/);
    await h.openCalc('spring-impact', `${SPRING}&lang=cs`);
    assert.ok(await h.canvasDrawn((await h.plots())[0]), 'first plot drawn');
  });
});

function close(a, b, rel = 1e-6) {
  return Number.isFinite(a) && Math.abs(a - b) <= rel * Math.abs(b);
}

describe('Czech copies and files use the decimal comma and keep units', () => {
  /**
   * The values of a copy: the last column of each line of its blocks (names and notes may cite
   * the book's equations and sections, such as (3.3), which are numbered with a point in every
   * language; the link of the state keeps its decimal points too).
   */
  const textValues = (text) =>
    text
      .split('\n')
      .filter((l) => l.startsWith('  ') && !/https?:\/\//.test(l))
      .map((l) => l.trim().split(/\s{2,}/).pop().replace(/\(\d+\.\d+\)/g, '(eq)'));
  const markdownValues = (md) =>
    md
      .split('\n')
      .filter((l) => l.startsWith('| ') && !l.includes('---'))
      .map((l) => l.split(' | ').pop().replace(/ \|$/, '').replace(/\(\d+\.\d+\)/g, '(eq)'));
  /** The numeric inputs on the page: name and the unit shown beside the field. */
  const numericInputs = () =>
    h.page.evaluate(() =>
      [...document.querySelectorAll('.field')]
        .map((field) => {
          const box = field.querySelector('input[type="text"][data-in]');
          const picker = field.querySelector('select[data-unit]');
          const fixed = field.querySelector('.unit-fixed');
          const unit = picker ? picker.selectedOptions[0]?.textContent : fixed?.textContent;
          const name = field.querySelector('label .name')?.textContent;
          return box && !box.disabled && unit && unit !== '–' ? { name, unit: unit.trim() } : null;
        })
        .filter(Boolean),
    );

  for (const [calc, query, plot] of [
    ['bar-impact', '', 'staircase'],
    ['stopping', 'case=spring-quadratic', 'x-t'],
    ['modes', 'masses=1.5,2.5,3.5', 'shapes'],
  ]) {
    test(`${calc}: text, Markdown and CSV have no decimal point; every input line has its unit`, async () => {
      await h.open(`c=${calc}&${query}&lang=cs`, { permissions: ['clipboard-read', 'clipboard-write'] });
      const clip = () => h.page.evaluate(() => navigator.clipboard.readText());
      const inputs = await numericInputs();
      assert.ok(inputs.length >= 2, `numeric inputs found: ${JSON.stringify(inputs)}`);

      await h.page.locator('[data-copy-results="text"]').click();
      const text = await waitUntil(clip, (t) => t.includes('Výsledky'), { message: 'text on the clipboard' });
      const values = textValues(text);
      assert.ok(values.length >= inputs.length + 3, `values found in:\n${text}`);
      assert.deepEqual(values.filter((v) => /\d\.\d/.test(v)), [], 'no decimal point in the text');
      assert.ok(values.some((v) => /\d,\d/.test(v)), `decimal commas in:\n${text}`);
      const inputBlock = text.split('Výsledky')[0];
      for (const { name, unit } of inputs) {
        const line = inputBlock.split('\n').find((l) => l.includes(`  ${name}  `));
        assert.ok(line?.trimEnd().endsWith(` ${unit}`), `input "${name}" copied with its unit ${unit}: ${JSON.stringify(line)}`);
      }

      await h.page.locator('[data-copy-results="markdown"]').click();
      const md = await waitUntil(clip, (t) => t.startsWith('**['), { message: 'Markdown on the clipboard' });
      const mdValues = markdownValues(md);
      assert.ok(mdValues.length >= inputs.length + 3, `values found in:\n${md}`);
      assert.deepEqual(mdValues.filter((v) => /\d\.\d/.test(v)), [], 'no decimal point in the Markdown');
      for (const { name, unit } of inputs) {
        assert.ok(
          md.split('\n').some((l) => l.includes(`| ${name} |`) && l.endsWith(` ${unit} |`)),
          `input "${name}" in the Markdown with its unit ${unit}`,
        );
      }

      await h.showPlot(plot);
      const [file] = await Promise.all([h.page.waitForEvent('download'), h.page.locator(`[data-export-csv="${plot}"]`).click()]);
      const csv = fs.readFileSync(await file.path(), 'utf8').replace(/^\uFEFF/, '');
      const [header, ...rows] = csv.trim().split('\n');
      assert.match(header, /^křivka;/, `fields separated by ";": ${header}`);
      assert.ok(rows.length > 5, `rows of data (${rows.length})`);
      const numbers = rows.flatMap((r) => r.split(';').slice(-2));
      assert.deepEqual(numbers.filter((n) => /\d\.\d/.test(n)), [], 'no decimal point in the CSV');
      assert.ok(numbers.some((n) => /\d,\d/.test(n)), 'decimal commas in the CSV');
      assert.ok(numbers.every((n) => Number.isFinite(Number(n.replace(',', '.').replace('−', '-')))), 'CSV numbers read back');
    });
  }
});
