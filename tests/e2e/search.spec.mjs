// The index's search box beyond the contract's basics: every word of the query must occur in a
// calculator's id, title, summary, chapter title, section or equation numbers; letters match
// whatever their case, Czech ones too; the message when nothing matches; and a chapter without
// a match is hidden with its heading.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { harness, waitUntil } from './harness.mjs';

const h = harness();

const visible = () =>
  h.page.evaluate(() => [...document.querySelectorAll('a[data-calc]')].filter((a) => a.checkVisibility()).map((a) => a.dataset.calc));
const visibleChapters = () =>
  h.page.evaluate(() => [...document.querySelectorAll('.index .chapter')].filter((c) => c.checkVisibility()).length);

async function search(text) {
  const box = h.page.locator('input[data-search]');
  await box.fill(text);
  await h.settle();
}

describe('search on the index', () => {
  test('an equation number finds the calculator that implements it', async () => {
    await h.open('');
    const all = await visible();
    await search('4.38');
    const found = await waitUntil(visible, (v) => v.length < all.length, { message: 'the search narrows the list' });
    assert.ok(found.includes('stopping'), `4.38 finds stopping: ${found}`);
    assert.equal(await visibleChapters(), 1, 'only the chapter with a match shows');
    await search('');
    await waitUntil(visible, (v) => v.length === all.length, { message: 'clearing the search shows all again' });
  });

  test('every word must occur, in any case; nothing found says so', async () => {
    await h.open('');
    await search('SPRING impact');
    const found = await waitUntil(visible, (v) => v.includes('spring-impact'), { message: 'spring-impact found' });
    assert.ok(!found.includes('stopping'), `stopping does not hold both words: ${found}`);
    assert.equal(await h.page.locator('.index .empty').count(), 0, 'no "no match" message while something matches');
    await search('spring zzqxq');
    await waitUntil(visible, (v) => v.length === 0, { message: 'no calculator holds both words' });
    assert.equal((await h.page.locator('.index .empty').innerText()).trim(), 'No calculator matches.');
  });

  test('Czech: capital letters with diacritics match lowercase ones', async () => {
    await h.open('lang=cs');
    await search('PRŮBĚHY ZASTAVOVÁNÍ');
    const found = await waitUntil(visible, (v) => v.includes('stopping'), { message: 'Průběhy zastavování found' });
    assert.ok(found.length < 42, `the search narrows the list: ${found.length}`);
  });
});
