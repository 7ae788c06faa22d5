// The corrections to the book, ?page=corrections: every entry with its parts in both languages,
// each addressable by its id (#A4), every citation on the calculators' pages a link to its entry
// (notes, preset labels, formula marks, descriptions), followed in the page and back again; in an
// embedded calculator the ids stay as text (an embed links only to its full calculator).
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { harness, waitUntil } from './harness.mjs';

const h = harness();

/** The entries on the page: [{ id, parts: { printed, corrected, why, checked }, uses: [calc] }]. */
const entries = () =>
  h.page.evaluate(() =>
    [...document.querySelectorAll('[data-correction-entry]')].map((e) => ({
      id: e.id,
      title: e.querySelector('h3')?.textContent.trim(),
      parts: Object.fromEntries(['printed', 'corrected', 'why', 'checked'].map((p) => [p, e.querySelector(`dd.${p}`)?.textContent.trim() ?? ''])),
      uses: [...e.querySelectorAll('a[data-uses]')].map((a) => a.dataset.uses),
    })),
  );

const inView = (selector) =>
  h.page.evaluate((s) => {
    const r = document.querySelector(s)?.getBoundingClientRect();
    return !!r && r.top >= 0 && r.top < innerHeight;
  }, selector);

describe('the corrections page', () => {
  let all = [];
  for (const lang of ['en', 'cs']) {
    test(`lists every correction with its parts and calculators (${lang})`, async () => {
      await h.open(`page=corrections&lang=${lang}`);
      assert.equal(await h.page.locator('[data-corrections] h1').count(), 1);
      const found = await entries();
      assert.ok(found.length >= 25, `entries: ${found.length}`);
      for (const e of found) {
        assert.match(e.id, /^[ABC]\d+$/);
        assert.ok(e.title.startsWith(e.id) && e.title.length > e.id.length + 5, `${e.id}: a title (${e.title})`);
        for (const [part, text] of Object.entries(e.parts)) assert.ok(text.length > 5, `${e.id}: ${part}`);
        assert.ok(e.uses.length >= 1, `${e.id}: the calculators that use it`);
      }
      if (lang === 'en') all = found;
      else {
        assert.deepEqual(found.map((e) => e.id), all.map((e) => e.id), 'the same entries in both languages');
        assert.notDeepEqual(found.map((e) => e.parts.why), all.map((e) => e.parts.why), 'translated');
      }
      assert.equal(await h.page.locator('html').getAttribute('lang'), lang);
    });
  }

  test('an entry is addressable: ?page=corrections#A4 shows it, marked and focused', async () => {
    await h.open('page=corrections#A4');
    await waitUntil(() => inView('#A4'), Boolean, { message: '#A4 in view' });
    assert.equal(await h.page.locator('#A4').getAttribute('data-target'), '');
    assert.equal(await h.page.evaluate(() => document.activeElement?.id), 'A4');
    // The entry's own link is that address.
    const href = await h.page.locator('#A4 a.correction-id').getAttribute('href');
    assert.equal(new URL(href, h.page.url()).search, '?page=corrections');
    assert.equal(new URL(href, h.page.url()).hash, '#A4');
    // Another entry of the index: the page stays, the other entry comes into view.
    const history = await h.historyLength();
    await h.page.locator('.correction-index a[data-correction="B6"]').click();
    await waitUntil(() => inView('#B6'), Boolean, { message: '#B6 in view' });
    assert.equal(new URL(h.page.url()).hash, '#B6');
    assert.equal(await h.historyLength(), history, 'no new history entry for another place on the page');
  });

  test('an unknown page says so and shows the index', async () => {
    await h.open('page=errata');
    assert.equal(await h.page.locator('[data-index]').count(), 1);
    assert.ok((await h.notices()).join(' ').includes('errata'));
  });
});

describe('citations link to their entries', () => {
  test('every calculator an entry names cites it with a link, and each link leads to it', async () => {
    await h.open('page=corrections');
    const found = await entries();
    const byCalc = {};
    for (const e of found) for (const c of e.uses) (byCalc[c] ??= []).push(e.id);
    for (const [calc, ids] of Object.entries(byCalc)) {
      await h.page.goto(h.url(`c=${calc}`), { waitUntil: 'load' });
      await h.waitForRoot();
      const links = await h.page.evaluate(() =>
        [...document.querySelectorAll('a[data-correction]')].map((a) => ({ id: a.dataset.correction, href: a.getAttribute('href'), text: a.textContent })),
      );
      for (const id of ids) assert.ok(links.some((l) => l.id === id), `${calc} links to ${id}: ${JSON.stringify(links.map((l) => l.id))}`);
      for (const l of links) {
        assert.ok(found.some((e) => e.id === l.id), `${calc}: ${l.id} has an entry`);
        assert.equal(l.href, `?page=corrections#${l.id}`, `${calc}: the link of ${l.id}`);
        assert.ok(l.text.includes(l.id), `${calc}: the link reads ${l.id}`);
      }
      assert.ok(!(await h.page.evaluate(() => /\{[A-D]\d+\}/.test(document.body.innerText))), `${calc}: no citation left unrendered`);
    }
  });

  test('a note, a preset label and a formula mark link to the entry; the page follows and Back returns', async () => {
    await h.openCalc('stopping', 'case=spring-friction&F_t=20kN&lang=cs');
    assert.ok(await h.page.locator('[data-note="stopping.note.book_friction"] a[data-correction="A1"]').count(), 'the note links to A1');
    assert.ok(await h.page.locator('.preset a[data-correction="A1"]').count(), 'the preset label links to A1');
    assert.ok(await h.page.locator('.equation a[data-correction="A1"]').count(), 'the formula (4.35*) links to A1');
    const before = h.page.url();
    await h.page.locator('[data-note="stopping.note.book_friction"] a[data-correction="A1"]').click();
    await h.page.waitForSelector('[data-corrections]');
    const url = new URL(h.page.url());
    assert.equal(url.searchParams.get('page'), 'corrections');
    assert.equal(url.searchParams.get('lang'), 'cs', 'the language is kept');
    assert.equal(url.searchParams.get('c'), null);
    assert.equal(url.hash, '#A1');
    await waitUntil(() => inView('#A1'), Boolean, { message: '#A1 in view' });
    await h.page.goBack();
    await h.page.waitForSelector('section[data-calculator="stopping"]');
    assert.equal(h.page.url(), before, 'Back returns to the calculator in its state');
    assert.equal(await h.value('case'), 'spring-friction');
  });

  test('an embedded calculator shows the ids as text, without links', async () => {
    await h.open('c=bar-impact&embed=1');
    assert.equal(await h.page.locator('a[data-correction]').count(), 0);
    assert.ok((await h.page.locator('.notes').innerText()).includes('A4'));
  });
});
