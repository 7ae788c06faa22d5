// Startup (issue #30): the page shell that index.html paints before the wasm runs (tools/shell.mjs)
// shows the calculator's crumbs, title and summary, or the index, in the reader's language; the
// app takes over in place (the same boxes, the shell gone, no layout shift, also when the offline
// status appears on a phone's narrow header).
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { harness, REPO, waitUntil } from './harness.mjs';

const h = harness();
const PHONE = { width: 412, height: 823 };

/** The text of `key` in src/i18n/<lang>.txt. */
const textOf = (lang, key) => {
  const line = fs
    .readFileSync(path.join(REPO, 'src', 'i18n', `${lang}.txt`), 'utf8')
    .split('\n')
    .find((l) => l.startsWith(`${key} = `));
  return line?.slice(key.length + 3);
};

/** The boxes of the title and summary on the page, from `root` (the shell or the app). */
const boxes = (root) =>
  h.page.evaluate((sel) => {
    const box = (el) => {
      const r = el?.getBoundingClientRect();
      return r && [r.x, r.y, r.width, r.height].map(Math.round);
    };
    return { h1: box(document.querySelector(`${sel} h1`)), lead: box(document.querySelector(`${sel} .lead`)) };
  }, root);

/** Opens `query` with the packed wasm never arriving: only the shell can paint. */
async function openShellOnly(query) {
  await h.newPage({ viewport: PHONE });
  h.allow(/Failed to fetch|ERR_FAILED|net::ERR_/);
  await h.page.route(/\.wasm\.lzma$/, (route) => route.abort());
  await h.page.goto(h.url(query), { waitUntil: 'load' });
}

describe('page shell before the wasm', () => {
  test('a calculator link paints its crumbs, title and summary, and names the tab', async () => {
    await openShellOnly('c=stopping');
    assert.equal(await h.page.locator('#shell h1').textContent(), textOf('en', 'stopping.title'));
    assert.equal(await h.page.locator('#shell .lead').textContent(), textOf('en', 'stopping.summary'));
    assert.match(await h.page.locator('#shell .crumbs').textContent(), /Chapter 4 · Section 4\.1/);
    assert.equal(await h.page.title(), `${textOf('en', 'stopping.title')} — ${textOf('en', 'site.title')}`);
    assert.equal(await h.page.locator('[data-calculator], [data-index]').count(), 0, 'no app hook in the shell');
  });

  test('in the language of lang= or the browser', async () => {
    await openShellOnly('c=forced-vibration&lang=cs');
    assert.equal(await h.page.locator('#shell h1').textContent(), textOf('cs', 'forced-vibration.title'));
    assert.equal(await h.page.evaluate(() => document.documentElement.lang), 'cs');
    await h.newPage({ viewport: PHONE, locale: 'cs-CZ' });
    h.allow(/Failed to fetch|ERR_FAILED|net::ERR_/);
    await h.page.route(/\.wasm\.lzma$/, (route) => route.abort());
    await h.page.goto(h.url(''), { waitUntil: 'load' });
    assert.equal(await h.page.locator('#shell .index .lead').textContent(), textOf('cs', 'site.subtitle'));
  });

  test('the index lists every calculator, an embed shows no site chrome', async () => {
    await openShellOnly('');
    const cards = await h.page.locator('#shell a.card').count();
    await openShellOnly('c=spring-impact&embed=1');
    assert.equal(await h.page.locator('#shell[data-embed] h1').textContent(), textOf('en', 'spring-impact.title'));
    assert.equal(await h.page.locator('#shell .site-header').isVisible(), false);
    await h.open('');
    assert.equal(cards, await h.page.locator('[data-index] a.card').count(), 'as many cards as the app lists');
  });
});

describe('the app takes over', () => {
  test('with the titles and summaries the shell carries, in both languages', async () => {
    // The release build's wasm reads them from the shell (tools/build.rs, src/i18n/mod.rs).
    for (const lang of ['en', 'cs']) {
      await h.open(`lang=${lang}`);
      const cards = await h.page.locator('[data-index] a.card').evaluateAll((links) =>
        links.map((a) => [a.getAttribute('href'), a.querySelector('.card-title').textContent, a.querySelector('.card-summary').textContent]),
      );
      assert.ok(cards.length >= 40, `${cards.length} cards`);
      for (const [href, title, summary] of cards) {
        const id = new URLSearchParams(href.split('?')[1]).get('c');
        assert.equal(title, textOf(lang, `${id}.title`), `${lang}: the title of ${id}`);
        assert.equal(summary, textOf(lang, `${id}.summary`), `${lang}: the summary of ${id}`);
      }
      await h.open(`c=hydraulic-shock&lang=${lang}`);
      assert.equal(await h.page.locator('[data-calculator] h1').textContent(), textOf(lang, 'hydraulic-shock.title'));
    }
  });

  for (const query of ['c=stopping', 'c=spring-impact&embed=1']) {
    test(`in place, without a layout shift (?${query}, phone)`, async () => {
      await openShellOnly(query);
      const before = await boxes('#shell');
      await h.newPage({ viewport: PHONE });
      await h.page.addInitScript(() => {
        window.__shifts = 0;
        new PerformanceObserver((list) => {
          for (const e of list.getEntries()) window.__shifts += e.value;
        }).observe({ type: 'layout-shift', buffered: true });
      });
      await h.page.goto(h.url(query), { waitUntil: 'load' });
      await h.waitForRoot();
      assert.equal(await h.page.locator('#shell').count(), 0, 'the shell is gone');
      assert.deepEqual(await boxes('[data-calculator]'), before, 'title and summary where the shell had them');
      if (!query.includes('embed')) {
        await waitUntil(() => h.page.locator('[data-offline="ready"]').count(), (n) => n === 1, { message: 'offline status shown' });
      }
      assert.equal(await h.page.evaluate(() => window.__shifts), 0, 'cumulative layout shift');
    });
  }
});
