// Units on every page: for every calculator on the index and every number or list input, a value
// typed in each offered unit gives the same results (data-si of every output, relative 1e-9) as
// the same value typed in SI; lists typed with ';' are read and counted; a unit the field does
// not know gives a message that names the units it accepts.
//
// The conversion factors below are written from their definitions (SI Brochure 9th ed.,
// NIST SP 811 appendix B, ISO 80000-3), independently of src/units.rs: a unit a picker offers
// that is missing here fails the test, so it has to be checked against its definition.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { harness, close } from './harness.mjs';

const h = harness();

const INCH = 0.0254;
const FOOT = 12 * INCH;
const POUND = 0.45359237;
const G_N = 9.80665;
const LBF = POUND * G_N;

/** SI factor of a unit symbol; `units` are all symbols of the same picker (they tell `g` the
 * acceleration from `g` the gram, and `Hz` as an angular frequency from `Hz` as a rate). */
function factor(symbol, units) {
  const acceleration = units.includes('m/s²');
  const angular = units.includes('rad/s');
  const table = {
    '': 1, '%': 0.01,
    kg: 1, g: acceleration ? G_N : 1e-3, t: 1e3, lb: POUND,
    m: 1, 'µm': 1e-6, mm: 1e-3, cm: 1e-2, km: 1e3, in: INCH, ft: FOOT,
    s: 1, 'µs': 1e-6, ms: 1e-3, min: 60, h: 3600,
    'm/s': 1, 'mm/s': 1e-3, 'km/h': 1000 / 3600, mph: 5280 * FOOT / 3600, 'ft/s': FOOT,
    'm/s²': 1,
    N: 1, kN: 1e3, MN: 1e6, lbf: LBF,
    'N/m': 1, 'N/mm': 1e3, 'kN/m': 1e3, 'kN/mm': 1e6, 'MN/m': 1e6, 'lbf/in': LBF / INCH,
    'm/N': 1, 'mm/N': 1e-3, 'mm/kN': 1e-6,
    'N·s/m': 1, 'kN·s/m': 1e3,
    '1/m': 1, '1/mm': 1e3,
    Pa: 1, kPa: 1e3, MPa: 1e6, GPa: 1e9, bar: 1e5, psi: LBF / (INCH * INCH),
    J: 1, mJ: 1e-3, kJ: 1e3, 'ft·lbf': FOOT * LBF,
    deg: Math.PI / 180, rad: 1,
    'rad/s': 1, Hz: angular ? 2 * Math.PI : 1, rpm: (2 * Math.PI) / 60,
    '1/s': 1, '1/h': 1 / 3600,
    'm²': 1, 'cm²': 1e-4, 'mm²': 1e-6,
    'm⁴': 1, 'cm⁴': 1e-8, 'mm⁴': 1e-12,
    'm³': 1, 'cm³': 1e-6, 'mm³': 1e-9, L: 1e-3,
    'N·m': 1, 'N·mm': 1e-3, 'kN·m': 1e3,
    'Pa·√m': 1, 'MPa·√m': 1e6,
    'J/m²': 1, 'J/cm²': 1e4, 'kJ/m²': 1e3,
    'J/m³': 1, 'kJ/m³': 1e3, 'MJ/m³': 1e6,
    'Pa·s': 1, 'mPa·s': 1e-3, 'MPa·s': 1e6, 'GPa·s': 1e9,
    'Pa⁻¹': 1, 'MPa⁻¹': 1e-6, 'GPa⁻¹': 1e-9,
    'm/N^(2/3)': 1, 'µm/N^(2/3)': 1e-6,
    'kg/m³': 1, 'g/cm³': 1e3, 't/m³': 1e3,
    W: 1, kW: 1e3,
    'kg·m²': 1,
    'J/kg': 1, 'kJ/kg': 1e3,
    kHz: 1e3,
    'm²/s': 1, 'mm²/s': 1e-6,
    'W/(m²·K)': 1, 'W/(m·K)': 1,
  };
  assert.ok(symbol in table, `unit “${symbol}” (picker: ${units.join(' ')}) has no defining value in this test`);
  return table[symbol];
}

/** The SI unit among a picker's units: the one with factor 1 (radians for angles). */
function siUnit(units) {
  if (units.includes('rad')) return 'rad';
  return units.find((u) => factor(u, units) === 1) ?? '';
}

/** A number as typed: full double precision, so that nothing is lost on the way. */
const num = (x) => String(x);

/** The calculators the index links to (so calculators added later are covered too). */
async function calculatorsOnIndex() {
  await h.open('');
  return h.page.evaluate(() => [...new Set([...document.querySelectorAll('[data-calc]')].map((a) => a.dataset.calc))]);
}

/** Every field now on the page: text inputs with their unit picker (or fixed unit). */
function fieldsOnPage() {
  return h.page.evaluate(() =>
    [...document.querySelectorAll('input[type=text][data-in]')]
      // Text inputs (variables, formulas) carry no unit.
      .filter((e) => !e.disabled && !e.classList.contains('text-input'))
      .map((e) => {
        const id = e.dataset.in;
        const picker = document.querySelector(`select[data-unit="${CSS.escape(id)}"]`);
        const fixed = e.closest('.control')?.querySelector('.unit-fixed')?.textContent.trim() ?? '';
        return {
          id,
          text: e.value,
          unit: picker ? picker.value : fixed,
          units: picker ? [...picker.options].map((o) => o.value) : [fixed],
          labels: picker ? [...picker.options].map((o) => o.textContent.trim()) : [fixed],
          list: !!document.querySelector(`[data-count="${CSS.escape(id)}"]`),
        };
      }),
  );
}

/** Replace the text of field `id` in one input event (fast; the calculators recompute once). */
async function fill(id, text) {
  await h.$in(id).fill(text);
  await h.settle();
}

/**
 * In one round trip to the page: optionally choose `unit` in the field's picker, put `text` in
 * field `id` (one input event), let the page react, and read every output's data-si, the
 * field's message and its value count.
 */
function act(id, text, unit = null) {
  return h.page.evaluate(
    async ([id, text, unit]) => {
      const q = CSS.escape(id);
      if (unit !== null) {
        const picker = document.querySelector(`select[data-unit="${q}"]`);
        picker.value = unit;
        picker.dispatchEvent(new Event('change', { bubbles: true }));
      }
      const field = document.querySelector(`input[data-in="${q}"]`);
      field.value = text;
      field.dispatchEvent(new Event('input', { bubbles: true }));
      await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => setTimeout(r, 0))));
      const alert = document.querySelector(`[role="alert"][data-err="${q}"]`);
      return {
        outputs: Object.fromEntries([...document.querySelectorAll('[data-out]')].map((e) => [e.dataset.out, e.getAttribute('data-si')])),
        error: alert?.textContent.trim() || null,
        count: document.querySelector(`[data-count="${q}"]`)?.textContent.trim() ?? null,
      };
    },
    [id, text, unit],
  );
}

/** data-si of every output, as strings (null where there is none). */
const outputs = () => h.outputs();

function sameOutputs(got, want, what) {
  for (const [id, si] of Object.entries(want)) {
    const g = got[id];
    if (si === null) {
      assert.equal(g, null, `${what}: [data-out=${id}] has no data-si in SI, but ${g} here`);
      continue;
    }
    const a = si.split(',').map(Number);
    const b = (g ?? '').split(',').map(Number);
    assert.equal(b.length, a.length, `${what}: [data-out=${id}] ${g} vs ${si}`);
    a.forEach((x, n) => assert.ok(close(b[n], x, 1e-9, 1e-300), `${what}: [data-out=${id}] ${g} ≠ ${si} (SI)`));
  }
}

/** The field's current value(s) in SI, read from its text and picker. */
function siValues(field) {
  const items = field.list ? field.text.split(/[;,]/).map((s) => s.trim()).filter(Boolean) : [field.text.trim()];
  const values = items.map(Number);
  if (values.some((v) => !Number.isFinite(v))) return null;
  const f = factor(field.unit, field.units);
  return values.map((v) => v * f);
}

/** The checks for one field: every unit against SI, an unknown unit, `;` lists. */
async function checkField(field, calc) {
  const si = siValues(field);
  if (si === null) return false; // not a plain number (e.g. the massive toggle's ∞)
  const what = `${calc}.${field.id}`;
  const sep = field.list ? '; ' : '';
  const typeIn = (unit) => si.map((v) => `${num(v / factor(unit, field.units))} ${unit}`.trim()).join(sep);
  const bareIn = (unit) => si.map((v) => num(v / factor(unit, field.units))).join(sep);

  // A pure number has no unit symbol to type: its baseline picks the SI entry ("–") instead.
  const si0 = siUnit(field.units);
  const baseline = await act(field.id, typeIn(si0), si0 === '' && field.unit !== '' ? '' : null);
  const want = baseline.outputs;
  if (baseline.error !== null || !Object.values(want).some((v) => v !== null)) return false; // no result in this state
  for (const unit of field.units) {
    // Typed with its unit, and as a bare number with the unit chosen in the picker.
    for (const [text, picked] of [[typeIn(unit), null], [bareIn(unit), field.units.length > 1 ? unit : null]]) {
      if (picked === null && text === bareIn(unit) && unit !== field.unit) continue;
      const got = await act(field.id, text, picked);
      const how = `${what} “${text}”${picked ? ` with the picker on ${picked}` : ''}`;
      assert.equal(got.error, null, `${how} is accepted`);
      sameOutputs(got.outputs, want, how);
      if (field.list) assert.equal(got.count, si.length === 1 ? '1 value' : `${si.length} values`, `${how}: count shown`);
    }
  }
  // A unit nobody knows: the message names every unit the field accepts.
  const refused = await act(field.id, `${num(si[0])} furlong`);
  assert.ok(refused.error, `${what}: “furlong” is refused with a message`);
  for (const label of field.labels.filter((l) => l !== '' && l !== '–')) {
    assert.ok(refused.error.includes(label), `${what}: the message names ${label}: ${refused.error}`);
  }
  await act(field.id, typeIn(siUnit(field.units)));
  return true;
}

/** Visible choice selects: id → option values. */
const choicesOnPage = () =>
  h.page.evaluate(() =>
    [...document.querySelectorAll('select[data-in]')].map((e) => ({ id: e.dataset.in, options: [...e.options].map((o) => o.value) })),
  );

describe('every offered unit gives the SI results, on every calculator', () => {
  test('all calculators on the index, all inputs, all units', async () => {
    const calculators = await calculatorsOnIndex();
    assert.ok(calculators.length >= 10, `calculators on the index: ${calculators}`);
    const started = Date.now();
    const report = [];
    for (const calc of calculators) {
      const opened = Date.now();
      await h.openCalc(calc);
      const checked = new Set();
      let numeric = 0;
      const checkVisible = async () => {
        const fields = await fieldsOnPage();
        numeric += fields.length;
        for (const field of fields) {
          if (checked.has(field.id)) continue;
          if (await checkField(field, calc)) checked.add(field.id);
        }
      };
      await checkVisible();
      // Inputs shown only for some choices: walk through every option of every choice.
      const seen = new Set();
      for (let round = 0; round < 3; round++) {
        for (const choice of await choicesOnPage()) {
          for (const option of choice.options) {
            if (seen.has(`${choice.id}=${option}`)) continue;
            // A choice hidden by another one's current option waits for a later round.
            if (!(await h.page.locator(`select[data-in="${choice.id}"]`).first().isVisible())) break;
            seen.add(`${choice.id}=${option}`);
            await h.setInput(choice.id, option);
            await checkVisible();
          }
        }
      }
      // Calculators of text inputs only (dimensional analysis) have no unit to check.
      assert.ok(checked.size > 0 || numeric === 0, `${calc}: some input was checked`);
      report.push(`${calc} (${((Date.now() - opened) / 1000).toFixed(1)} s): ${[...checked].join(' ')}`);
    }
    console.log(`checked in ${((Date.now() - started) / 1000).toFixed(1)} s:\n  ${report.join('\n  ')}`);
  });
});

describe('typed spellings, lists and links', () => {
  test('stopping R: 1/mm typed in every spelling, and linked', async () => {
    await h.openCalc('stopping', 'case=spring-quadratic&R=0.0037/mm');
    const want = await outputs();
    assert.ok(Object.values(want).some((v) => v !== null), 'results for R = 0.0037/mm');
    const spellings = ['0.0037 1/mm', '0.0037/mm', '0.0037 /mm', '0.0037 mm^-1', '0.0037 mm⁻¹', '0.0037', '3.7 1/m', '3.7/m', '3.7 m⁻¹'];
    for (const text of spellings) {
      await fill('R', text);
      assert.equal(await h.errorText('R'), null, `“${text}” accepted`);
      sameOutputs(await outputs(), want, `R typed “${text}”`);
    }
    await h.setUnit('R', '1/mm');
    await fill('R', '0.0037');
    assert.equal(h.query().get('R'), '0.0037/mm', 'the link writes 0.0037 in 1/mm as 0.0037/mm');
    await h.reload();
    sameOutputs(await outputs(), want, 'the link read back');
  });

  test('stopping a_allow=3.7g is 3.7 standard gravities; the picker says g₀', async () => {
    await h.openCalc('stopping', 'limit=deceleration&a_allow=3.7g');
    const a = await h.page.evaluate(() => document.querySelector('select[data-unit="a_allow"]')?.selectedOptions[0]?.textContent.trim());
    assert.equal(a, 'g₀');
    const want = await outputs();
    await fill('a_allow', `${num(3.7 * G_N)} m/s²`);
    sameOutputs(await outputs(), want, 'a_allow = 3.7 × 9.80665 m/s²');
  });

  test('springs: a list typed with ";" is two values and says so', async () => {
    await h.openCalc('springs');
    await fill('k_list', '500; 200');
    const count = await h.page.locator('[data-count="k_list"]').textContent();
    assert.equal(count.trim(), '2 values');
    assert.equal(h.query().get('k_list'), '500000,200000', 'the link stays comma-separated SI');
    const semicolons = await outputs();
    await fill('k_list', '500, 200');
    sameOutputs(await outputs(), semicolons, 'the same list with commas');
    await fill('k_list', '500');
    assert.equal((await h.page.locator('[data-count="k_list"]').textContent()).trim(), '1 value');
  });
});
