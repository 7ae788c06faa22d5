// Export and print: a plot saved as PNG at device resolution and as CSV (quantities and SI units
// in the header), the results copied with their inputs as text and Markdown, and the print
// stylesheet laying out the current calculator on A4 and Letter.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import { harness, waitUntil, assertClose, SHOT_DIR } from './harness.mjs';

const h = harness();
const SPRING = 'm=1000&v0=10km/h&k=500N/mm';

/** Width and height of a PNG file from its IHDR chunk. */
function pngSize(buffer) {
  assert.equal(buffer.subarray(1, 4).toString('latin1'), 'PNG', 'a PNG file');
  return { width: buffer.readUInt32BE(16), height: buffer.readUInt32BE(20) };
}

async function download(selector) {
  const [file] = await Promise.all([h.page.waitForEvent('download'), h.page.locator(selector).click()]);
  const path = await file.path();
  return { name: file.suggestedFilename(), data: fs.readFileSync(path) };
}

describe('plot export', () => {
  test('PNG at device resolution (2×) and CSV with quantities and SI units', async () => {
    await h.open(`c=spring-impact&${SPRING}`, { deviceScaleFactor: 2 });
    await h.canvasStats('force');
    const canvas = await h.page.evaluate(() => {
      const c = document.querySelector('canvas[data-plot="force"]');
      return { width: c.width, height: c.height, cssWidth: c.getBoundingClientRect().width };
    });
    assert.ok(Math.abs(canvas.width - 2 * canvas.cssWidth) <= 2, `backing store at 2× (${canvas.width} for ${canvas.cssWidth} CSS px)`);

    const png = await download('[data-export-png="force"]');
    assert.equal(png.name, 'spring-impact-force.png');
    assert.deepEqual(pngSize(png.data), { width: canvas.width, height: canvas.height }, 'the PNG has the device pixels of the canvas');

    const csv = await download('[data-export-csv="force"]');
    assert.equal(csv.name, 'spring-impact-force.csv');
    const text = csv.data.toString('utf8').replace(/^\uFEFF/, '');
    const [header, ...rows] = text.trim().split('\n');
    assert.match(header, /^curve,\S+ \[s\],F \[N\]$/, `header names the quantities and SI units: ${header}`);
    assert.ok(rows.length > 20, `many points (${rows.length})`);
    const points = rows.map((r) => r.split(',').slice(-2).map(Number));
    for (const [x, y] of points) assert.ok(Number.isFinite(x) && Number.isFinite(y), `finite values: ${x}, ${y}`);
    const fmax = await h.readSi('F_max');
    assertClose(Math.max(...points.map(([, y]) => y)), fmax, 2e-3, 'the CSV peak force is F_max in newtons');
  });

  test('data table on demand is the text alternative of the plot', async () => {
    await h.openCalc('spring-impact', SPRING);
    const toggle = h.page.locator('[data-plot-table-toggle="force"]');
    assert.equal(await toggle.getAttribute('aria-expanded'), 'false');
    assert.equal(await h.page.locator('table[data-plot-table="force"]').count(), 0, 'no table until asked');
    await toggle.focus();
    await h.page.keyboard.press('Enter');
    const table = h.page.locator('table[data-plot-table="force"]');
    await table.waitFor({ state: 'visible' });
    assert.equal(await toggle.getAttribute('aria-expanded'), 'true');
    assert.match(await table.locator('caption').innerText(), /force/i);
    assert.ok((await table.locator('tbody tr').count()) >= 10, 'rows of data');
  });
});

describe('results copied with their inputs', () => {
  test('as plain text and as Markdown', async () => {
    await h.open('c=restitution&h0=1&hf=0.25', { permissions: ['clipboard-read', 'clipboard-write'] });
    const clip = () => h.page.evaluate(() => navigator.clipboard.readText());
    await h.page.locator('[data-copy-results="text"]').click();
    const text = await waitUntil(clip, (t) => t.includes('Results'), { message: 'text on the clipboard' });
    assert.match(text, /^Coefficient of restitution from a drop test\n/);
    assert.match(text, /Inputs\n[\s\S]*h_f\s+rebound height\s+0\.25 m\n/);
    assert.match(text, /Results\n[\s\S]*\be\s+coefficient of restitution.*0\.5000\n/);
    assert.ok(text.trim().endsWith(h.page.url()), 'ends with the link of the state');

    await h.page.locator('[data-copy-results="markdown"]').click();
    const md = await waitUntil(clip, (t) => t.startsWith('**['), { message: 'Markdown on the clipboard' });
    assert.equal((md.match(/^\|---\|---\|--:\|$/gm) ?? []).length, 2, 'two tables');
    assert.match(md, /^\| h_f \| rebound height \| 0\.25 m \|$/m);
    assert.match(md, /^\| e \| coefficient of restitution .* \| 0\.5000 \|$/m);

    await h.setInput('hf', 'abc');
    assert.equal(await h.page.locator('[data-copy-results="text"]').isDisabled(), true, 'nothing to copy while invalid');
  });
});

describe('print', () => {
  // Paper widths in CSS pixels at 96 dpi: A4 210 mm, Letter 8.5 in.
  for (const [paper, width, height] of [['A4', 794, 1123], ['Letter', 816, 1056]]) {
    test(`the calculator prints cleanly on ${paper}`, async () => {
      await h.openCalc('spring-impact', SPRING);
      await h.page.setViewportSize({ width, height });
      await h.page.emulateMedia({ media: 'print' });
      await h.settle();
      const layout = await h.page.evaluate(() => {
        const shown = (s) => [...document.querySelectorAll(s)].some((e) => e.checkVisibility());
        return {
          overflow: document.documentElement.scrollWidth - window.innerWidth,
          hidden: ['.site-header', '.site-footer', '.presets', '.form-actions', '.plot-export', '.results-copy', '[data-share-open]'].filter(shown),
          shown: ['.inputs', '.results', 'canvas[data-plot]', '.formulas', '.notes'].filter(shown),
          plotsFit: [...document.querySelectorAll('canvas[data-plot]')].every((c) => c.getBoundingClientRect().right <= window.innerWidth),
        };
      });
      assert.ok(layout.overflow <= 0, `no horizontal overflow (${layout.overflow} px)`);
      assert.deepEqual(layout.hidden, [], 'controls and site chrome are not printed');
      assert.deepEqual(layout.shown, ['.inputs', '.results', 'canvas[data-plot]', '.formulas', '.notes']);
      assert.ok(layout.plotsFit, 'plots within the page width');
      await h.canvasStats('force');
      fs.mkdirSync(SHOT_DIR, { recursive: true });
      await h.page.screenshot({ path: `${SHOT_DIR}/print-${paper}.png`, fullPage: true });
      const pdf = await h.page.pdf({ format: paper, printBackground: true });
      assert.equal(pdf.subarray(0, 5).toString('latin1'), '%PDF-');
      const pages = (pdf.toString('latin1').match(/\/Type\s*\/Page[^s]/g) ?? []).length;
      assert.ok(pages >= 1 && pages <= 4, `a few ${paper} pages (${pages})`);
    });
  }
});
