// Czech interface: lang= deep links, <html lang>, the EN | CS switch, the browser's
// language, decimal comma in results and typed input (links keep the decimal point).
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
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
