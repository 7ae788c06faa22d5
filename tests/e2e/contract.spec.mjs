// The app's DOM/URL contract: index, search, notices for bad URLs, no errors, no foreign requests,
// served from a sub-path. Every test also fails on console errors, page errors, HTTP errors and
// requests outside the origin (see harness.mjs).
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { harness, BASE_PATH, waitUntil } from './harness.mjs';

const h = harness();

// Calculators that must be on the index (chapter 2 plus the stopping-course one used by the benchmark).
const REQUIRED = ['collision', 'restitution', 'oblique', 'hammer', 'ballistic-pendulum', 'spring-impact'];

const visibleCalcs = () =>
  h.page.evaluate(() =>
    [...document.querySelectorAll('a[data-calc]')].filter((a) => !a.hidden && !a.closest('[hidden]')).map((a) => a.dataset.calc),
  );

describe('index page', () => {
  test('lists every calculator with a link', async () => {
    await h.open('');
    assert.equal(await h.page.locator('[data-index]').count(), 1, 'one [data-index] root');
    assert.equal(await h.page.locator('[data-calculator]').count(), 0, 'no calculator on the index');
    const ids = await h.page.evaluate(() => [...document.querySelectorAll('a[data-calc]')].map((a) => a.dataset.calc));
    for (const id of REQUIRED) assert.ok(ids.includes(id), `index links to ${id} (found ${ids.join(', ')})`);
    assert.equal(new Set(ids).size, ids.length, 'each calculator listed once');
    assert.deepEqual((await visibleCalcs()).sort(), [...ids].sort(), 'all visible before searching');
    assert.deepEqual(await h.findNaN(), []);
  });

  test('search box filters the calculators', async () => {
    await h.open('');
    const search = h.page.locator('input[data-search]');
    assert.equal(await search.count(), 1, 'one input[data-search]');
    const all = await visibleCalcs();

    await search.click();
    await h.page.keyboard.type('pendulum');
    await h.settle();
    let vis = await waitUntil(visibleCalcs, (v) => v.length < all.length, { message: 'search hides some links' });
    assert.ok(vis.includes('ballistic-pendulum'), `'pendulum' keeps ballistic-pendulum visible: ${vis}`);
    assert.ok(!vis.includes('spring-impact'), `'pendulum' hides spring-impact: ${vis}`);
    const link = h.page.locator('a[data-calc="spring-impact"]');
    assert.ok(await link.evaluate((a) => a.closest('[hidden]') !== null), 'hidden attribute on the link (or its list item)');
    assert.ok(await link.isHidden(), 'the non-matching link is not visible');

    await search.press('ControlOrMeta+a');
    await h.page.keyboard.type('zzqxq-no-such-thing');
    vis = await waitUntil(visibleCalcs, (v) => v.length === 0, { message: 'nonsense search hides everything' });

    await search.press('ControlOrMeta+a');
    await search.press('Backspace');
    vis = await waitUntil(visibleCalcs, (v) => v.length === all.length, { message: 'clearing the search shows everything' });
  });

  test('a link opens its calculator under the same sub-path, Back returns to the index', async () => {
    await h.open('');
    const href = await h.page.locator('a[data-calc="spring-impact"]').getAttribute('href');
    assert.ok(href && !/^(\/|[a-z]+:)/i.test(href), `link is relative so it works from any path: ${href}`);
    const before = await h.historyLength();
    await h.page.locator('a[data-calc="spring-impact"]').click();
    await h.page.waitForSelector('section[data-calculator="spring-impact"]');
    const u = new URL(h.page.url());
    assert.equal(u.pathname, BASE_PATH, 'stays under the sub-path');
    assert.equal(u.searchParams.get('c'), 'spring-impact');
    assert.ok((await h.historyLength()) > before, 'choosing a calculator pushes a history entry');
    await h.page.goBack();
    await h.page.waitForSelector('[data-index]');
  });
});

describe('bad URLs', () => {
  test('unknown calculator id: page loads, says so in [data-notice], no crash', async () => {
    await h.open('c=no-such-calculator');
    const notices = await waitUntil(h.notices, (n) => n.length > 0, { message: '[data-notice] with text' });
    assert.ok(notices.join(' ').length > 5, `a readable notice: ${notices}`);
    assert.equal(await h.page.locator('section[data-calculator="no-such-calculator"]').count(), 0);
    assert.deepEqual(await h.findNaN(), []);
  });

  test('garbage value (?c=spring-impact&m=abc): notice, default used, results shown', async () => {
    await h.openCalc('spring-impact');
    const defM = await h.value('m');
    const defF = await h.waitSi('F_max');

    await h.openCalc('spring-impact', 'm=abc');
    const notices = await waitUntil(h.notices, (n) => n.length > 0, { message: '[data-notice] with text' });
    assert.ok(notices.join(' ').length > 5, `a readable notice: ${notices}`);
    assert.equal(await h.value('m'), defM, 'm falls back to its default');
    assert.ok(Number.isFinite(await h.waitSi('F_max')), 'results computed from the defaults');
    assert.equal(await h.readSi('F_max'), defF, 'same result as with the default m');
    assert.deepEqual(await h.findNaN(), []);
  });

  test('all garbage values and unknown parameters: still loads', async () => {
    await h.openCalc('collision', 'm1=%%%&m2=-&v10=1e999&e=x&zzz=1&c2=oops');
    assert.ok((await h.notices()).length > 0, 'a notice about the unreadable parts');
    assert.deepEqual(await h.findNaN(), []);
  });
});

describe('calculator page furniture', () => {
  test('fields carry data-in, numeric results data-si, copy-link button exists', async () => {
    await h.openCalc('spring-impact');
    const ins = await h.page.locator('[data-in]').count();
    assert.ok(ins >= 3, `at least m, v0, k: ${ins}`);
    for (const id of ['m', 'v0', 'k']) {
      assert.equal(await h.page.locator(`[data-in="${id}"]`).count(), 1, `one [data-in="${id}"]`);
      assert.equal(await h.page.locator(`select[data-unit="${id}"]`).count(), 1, `unit select for ${id}`);
    }
    const outs = await h.outputs();
    assert.ok(Object.keys(outs).length >= 4, `outputs: ${JSON.stringify(outs)}`);
    for (const id of ['F_max', 'a_max', 'x_b', 't_b']) assert.ok(Number.isFinite(parseFloat(outs[id])), `${id} has a finite data-si: ${outs[id]}`);
    assert.equal(await h.page.locator('button[data-copy-link]').count(), 1, 'a copy-link button');
    assert.equal(await h.page.locator('[role="alert"][data-err]').filter({ hasText: /\S/ }).count(), 0, 'no error shown for the defaults');
  });

  test('every calculator fits a 390 px phone screen, in Czech (the longer words): no sideways scrolling', async () => {
    await h.open('lang=cs');
    const ids = await h.page.evaluate(() => [...new Set([...document.querySelectorAll('[data-calc]')].map((a) => a.dataset.calc))]);
    assert.ok(ids.length >= 42, `calculators listed: ${ids.length}`);
    const wide = [];
    for (const id of ids) {
      await h.openCalc(id, 'lang=cs');
      await h.page.setViewportSize({ width: 390, height: 800 });
      await h.settle();
      const overflow = await h.page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
      if (overflow > 0) wide.push(`${id} (${overflow} px too wide)`);
    }
    assert.deepEqual(wide, []);
  });

  test('copy-link puts the current URL on the clipboard', async () => {
    await h.open('c=spring-impact&m=1000&v0=10km/h&k=500N/mm', { permissions: ['clipboard-read', 'clipboard-write'] });
    await h.page.locator('button[data-copy-link]').click();
    const text = await waitUntil(() => h.page.evaluate(() => navigator.clipboard.readText()), (t) => t.length > 0, { message: 'clipboard text' });
    const u = new URL(text, h.page.url());
    assert.equal(u.origin + u.pathname, h.server.url, `copied link points to this site: ${text}`);
    assert.equal(u.searchParams.get('c'), 'spring-impact');
    assert.equal(parseFloat(u.searchParams.get('m')), 1000);
  });

  test('the address bar follows edits once they pause, and a link read before that has the last edit', async () => {
    await h.open('c=spring-impact', { permissions: ['clipboard-read', 'clipboard-write'] });
    const entries = await h.historyLength();
    const field = h.$in('k');
    // A burst of edits 30 ms apart (faster than the pause): the link waits for the end of it.
    await field.click();
    for (const text of ['40', '410', '420', '430']) {
      await field.fill(text);
      await h.page.waitForTimeout(30);
    }
    assert.equal(await h.page.evaluate(() => document.documentElement.hasAttribute('data-url-pending')), true, 'an edit is pending');
    assert.notEqual(h.query().get('k'), '430N/mm', 'not written during the burst');
    await waitUntil(() => h.query().get('k'), (k) => k === '430N/mm', { message: 'k=430 N/mm written after the pause' });
    assert.equal(await h.page.evaluate(() => document.documentElement.hasAttribute('data-url-pending')), false);
    assert.equal(await h.historyLength(), entries, 'written in place, no history entries');
    // Copying the link right after an edit copies that edit.
    await field.fill('440');
    await h.page.locator('button[data-copy-link]').click();
    const text = await waitUntil(() => h.page.evaluate(() => navigator.clipboard.readText()), (t) => t.length > 0, { message: 'clipboard text' });
    assert.equal(new URL(text).searchParams.get('k'), '440N/mm', `copied link holds the last edit: ${text}`);
  });
});

describe('served from a sub-path, nothing leaves the origin', () => {
  test('all assets load from under the sub-path; the wasm is packed, unpacked once', async () => {
    await h.openCalc('spring-impact');
    const own = h.requests.filter((u) => !/^(data|blob|about):/.test(u));
    assert.ok(own.length >= 3, `html + js + wasm at least: ${own}`);
    for (const u of own) assert.ok(u.startsWith(h.server.url), `request under ${BASE_PATH}: ${u}`);
    // The release build ships the wasm LZMA-packed only (tools/post-build.mjs).
    assert.ok(!h.requests.some((u) => u.endsWith('.wasm')), 'no unpacked .wasm is fetched');
    const packed = h.responses.filter((r) => r.url.endsWith('.wasm.lzma'));
    assert.equal(packed.length, 1, 'the packed wasm is fetched once (the fetch takes the preload)');
    assert.equal(packed[0].status, 200);
    assert.deepEqual(h.console.filter((m) => /instantiateStreaming|MIME|not used/i.test(m.text)), [], 'no warning from the wasm loader');
    // The unpacked copy is kept, so the next load of this build does not unpack it again.
    const kept = await waitUntil(
      () => h.page.evaluate(async () => (await (await caches.open('impacts unpacked wasm')).keys()).map((r) => r.url)),
      (urls) => urls.length === 1,
      { message: 'one unpacked wasm kept' },
    );
    assert.equal(kept[0], packed[0].url);
    const timeline = () =>
      h.page.evaluate(() => performance.getEntries().filter((e) => e.name.startsWith('impacts: ')).map((e) => e.name));
    assert.deepEqual(await timeline(), ['impacts: unpack wasm'], 'the first load unpacks');
    const force = await h.waitSi('F_max');
    await h.reload();
    assert.equal(await h.waitSi('F_max'), force, 'F_max after the reload');
    assert.deepEqual(await timeline(), ['impacts: unpacked wasm kept'], 'the reload takes the kept copy');
    // Chromium warns about a preload still unused 3 s after the load.
    h.console = [];
    await h.page.waitForTimeout(3500);
    assert.deepEqual(h.console.filter((m) => /not used within/i.test(m.text)), [], 'the preload is taken on the reload too');
  });

  test('no console errors on the index and on every calculator', async () => {
    await h.open('');
    const ids = await h.page.evaluate(() => [...document.querySelectorAll('a[data-calc]')].map((a) => a.dataset.calc));
    for (const id of ids) {
      await h.openCalc(id);
      assert.deepEqual(h.unexpectedProblems(), [], `problems on ${id}`);
      assert.deepEqual(await h.findNaN(), [], `NaN/undefined/Infinity on ${id}`);
    }
  });
});
