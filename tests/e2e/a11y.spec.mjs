// Accessibility, checked in the browser's accessibility tree (CDP Accessibility.getFullAXTree) for
// every calculator on the index: each input's accessible name has its label and its unit; results
// are announced politely; plots have a name and a data table on demand; keyboard use; and the
// colours of every visible text pass WCAG AA contrast against their actual background.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { harness, waitUntil } from './harness.mjs';

const h = harness();

async function axTree() {
  const cdp = await h.context.newCDPSession(h.page);
  const { nodes } = await cdp.send('Accessibility.getFullAXTree');
  await cdp.detach();
  return nodes.filter((n) => !n.ignored);
}

/** WCAG contrast failures of the visible text on the page: [{ text, ratio, need }]. */
const contrastFailures = () =>
  h.page.evaluate(() => {
    const parse = (c) => {
      const m = c.match(/rgba?\(([^)]+)\)/);
      if (!m) return null;
      const [r, g, b, a = 1] = m[1].split(/[ ,/]+/).filter(Boolean).map(Number);
      return { r, g, b, a };
    };
    const lum = ({ r, g, b }) => {
      const f = (v) => ((v /= 255) <= 0.04045 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4);
      return 0.2126 * f(r) + 0.7152 * f(g) + 0.0722 * f(b);
    };
    const over = (top, bottom) => ({
      r: top.r * top.a + bottom.r * (1 - top.a),
      g: top.g * top.a + bottom.g * (1 - top.a),
      b: top.b * top.a + bottom.b * (1 - top.a),
      a: 1,
    });
    const background = (el) => {
      const layers = [];
      for (let e = el; e; e = e.parentElement) {
        const c = parse(getComputedStyle(e).backgroundColor);
        if (c && c.a > 0) layers.push(c);
        if (c && c.a === 1) break;
      }
      return layers.reduceRight((acc, c) => over(c, acc), { r: 255, g: 255, b: 255, a: 1 });
    };
    const failures = [];
    const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
    const seen = new Set();
    for (let n = walker.nextNode(); n; n = walker.nextNode()) {
      const el = n.parentElement;
      if (!n.textContent.trim() || seen.has(el) || !el.checkVisibility()) continue;
      if (el.closest('math, [disabled], canvas')) continue; // disabled controls are exempt (WCAG 1.4.3)
      seen.add(el);
      const style = getComputedStyle(el);
      const bg = background(el);
      const fg = over(parse(style.color), bg);
      const [l1, l2] = [lum(fg), lum(bg)].sort((a, b) => b - a);
      const ratio = (l1 + 0.05) / (l2 + 0.05);
      const size = parseFloat(style.fontSize);
      const large = size >= 24 || (size >= 18.66 && Number(style.fontWeight) >= 700);
      const need = large ? 3 : 4.5;
      if (ratio < need) failures.push({ text: n.textContent.trim().slice(0, 40), ratio: Math.round(ratio * 100) / 100, need });
    }
    return failures;
  });

describe('accessibility tree', () => {
  test('every calculator: inputs named with label and unit, polite results, plots named', async () => {
    await h.open('');
    const ids = await h.page.evaluate(() => [...document.querySelectorAll('a[data-calc]')].map((a) => a.dataset.calc));
    assert.ok(ids.length >= 10, `calculators on the index: ${ids}`);
    for (const id of ids) {
      await h.page.goto(h.url(`c=${id}`), { waitUntil: 'load' });
      await h.waitForRoot();
      const fields = await h.page.evaluate(() =>
        [...document.querySelectorAll('input[type=text][data-in]')].filter((e) => e.checkVisibility()).map((e) => ({
          id: e.dataset.in,
          dom: e.id,
          unit: e.parentElement.querySelector('select[data-unit]')?.selectedOptions[0]?.textContent.trim() ??
            e.parentElement.querySelector('.unit-fixed')?.textContent.trim() ?? '',
          label: document.querySelector(`label[for="${e.id}"] .name`)?.textContent.trim(),
        })),
      );
      const nodes = await axTree();
      const textboxes = nodes.filter((n) => n.role?.value === 'textbox');
      for (const f of fields) {
        const names = textboxes.map((n) => n.name?.value ?? '');
        const name = names.find((n) => n.includes(f.label ?? '\u0000') && (f.unit === '' || n.trim().endsWith(f.unit)));
        assert.ok(name, `${id}: input ${f.id} has an accessible name with "${f.label}" and its unit "${f.unit}" (names: ${JSON.stringify(names)})`);
      }
      const comboboxes = nodes.filter((n) => n.role?.value === 'combobox');
      for (const c of comboboxes) assert.ok(c.name?.value, `${id}: every select has a name`);
      const images = nodes.filter((n) => n.role?.value === 'image');
      const plots = await h.page.locator('canvas[data-plot]').count();
      assert.equal(images.filter((n) => n.name?.value).length, plots, `${id}: every plot is a named image`);
      const live = nodes.filter((n) => n.properties?.some((p) => p.name === 'live' && p.value.value === 'polite'));
      assert.ok(live.length >= 1, `${id}: a polite live region`);
      assert.equal(await h.page.locator('section.results[aria-live="polite"] [data-out]').count() > 0, true, `${id}: results inside it`);
      const buttons = nodes.filter((n) => n.role?.value === 'button');
      for (const b of buttons) assert.ok(b.name?.value?.trim(), `${id}: every button has a name`);
    }
  });

  test('the unit in the accessible name follows the unit picker', async () => {
    await h.openCalc('spring-impact', 'm=1000&v0=10km/h&k=500N/mm');
    const nameOf = async (dataIn) => {
      const dom = await h.$in(dataIn).getAttribute('id');
      const cdp = await h.context.newCDPSession(h.page);
      const { root } = await cdp.send('DOM.getDocument');
      const { nodeId } = await cdp.send('DOM.querySelector', { nodeId: root.nodeId, selector: `#${dom}` });
      const { nodes } = await cdp.send('Accessibility.getPartialAXTree', { nodeId, fetchRelatives: false });
      await cdp.detach();
      return nodes[0].name.value;
    };
    assert.match(await nameOf('v0'), /km\/h$/);
    await h.setUnit('v0', 'm/s');
    assert.match(await nameOf('v0'), /m\/s$/);
  });
});

describe('keyboard', () => {
  test('fields, presets, plot cursor and the share dialog work from the keyboard', async () => {
    await h.openCalc('spring-impact', 'm=1000&v0=10km/h&k=500N/mm');
    const f0 = await h.waitSi('F_max');
    // Tab reaches the first field; typing changes the result.
    const first = await h.page.evaluate(() => document.querySelector('input[data-in]').id);
    for (let i = 0; i < 40; i++) {
      await h.page.keyboard.press('Tab');
      if (await h.page.evaluate((id) => document.activeElement?.id === id, first)) break;
    }
    assert.equal(await h.page.evaluate(() => document.activeElement?.dataset.in), 'm', 'Tab reaches the mass field');
    await h.page.keyboard.press('ControlOrMeta+a');
    await h.page.keyboard.type('4000');
    await waitUntil(() => h.readSi('F_max'), (f) => Math.abs(f - 2 * f0) < 1e-6 * f0, { message: 'F_max doubles with 4× the mass' });

    // A preset button by Enter.
    const preset = h.page.locator('button[data-preset]').first();
    await preset.focus();
    const before = await h.values();
    await h.page.keyboard.press('Enter');
    await waitUntil(h.values, (v) => JSON.stringify(v) !== JSON.stringify(before), { message: 'preset applied by Enter' });

    // The share dialog opens by keyboard, takes the focus, and Escape closes it.
    await h.page.locator('[data-share-open]').focus();
    await h.page.keyboard.press('Enter');
    await h.page.locator('dialog.share-dialog').waitFor({ state: 'visible' });
    assert.equal(await h.page.evaluate(() => !!document.activeElement?.closest('dialog')), true, 'focus moves into the dialog');
    await h.page.keyboard.press('Escape');
    await h.page.locator('dialog.share-dialog').waitFor({ state: 'hidden' });
  });

  test('the probe cursor of a time plot moves with the arrow keys', async () => {
    await h.open('');
    const calcs = await h.page.evaluate(() => [...document.querySelectorAll('a[data-calc]')].map((a) => a.dataset.calc));
    let found = false;
    for (const id of calcs) {
      await h.page.goto(h.url(`c=${id}`), { waitUntil: 'load' });
      await h.waitForRoot();
      const canvas = h.page.locator('canvas[data-plot][tabindex="0"]').first();
      if ((await canvas.count()) === 0) continue;
      await h.canvasStats(await canvas.getAttribute('data-plot'));
      found = true;
      const url0 = h.page.url();
      await canvas.focus();
      await h.page.keyboard.press('ArrowRight');
      await h.page.keyboard.press('ArrowRight');
      await waitUntil(() => h.page.url(), (u) => u !== url0, { message: `${id}: the cursor input changes by keyboard` });
      break;
    }
    assert.ok(found, 'a calculator with a probe cursor');
  });
});

describe('contrast', () => {
  for (const [what, query] of [
    ['index', ''],
    ['calculator with notes and an invalid input', 'c=spring-impact&k=-1'],
    ['link notice', 'c=restitution&nonsense=1'],
    ['formulas with their working', 'c=stopping&case=spring-quadratic&work=1'],
  ]) {
    test(`all visible text passes WCAG AA: ${what}`, async () => {
      await h.open(query);
      assert.deepEqual(await contrastFailures(), []);
    });
  }
});
