// Embedding in course material: a course page (generated next to a copy of dist/, same origin)
// embeds two calculators with ?embed=1 (one with show=); both compute, post their heights so the
// parent's documented auto-size script resizes them, and keep their own URL state. Also the
// "Share / embed" dialog: the link of the current state, an iframe snippet, copy buttons.
import { describe, test, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { harness, BASE_PATH, DIST, waitUntil, assertClose } from './harness.mjs';
import { startServer } from '../../tools/static-server.mjs';

const h = harness();
const site = fs.mkdtempSync(path.join(os.tmpdir(), 'impacts-embed-'));

// The parent-side script of the README, verbatim, plus a log of the messages for the test.
const COURSE_PAGE = `<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>Lesson: impacts</title><link rel="icon" href="data:,"></head>
<body>
<h1>Lesson: impacts</h1>
<iframe id="bounce" src="./?c=restitution&amp;h0=1&amp;hf=0.25&amp;embed=1" title="Restitution" width="100%" height="200" style="border:0"></iframe>
<p>Between the two calculators.</p>
<iframe id="collide" src="./?c=collision&amp;m1=1&amp;m2=1&amp;v10=1&amp;v20=0&amp;e=1&amp;embed=1&amp;show=inputs,results" title="Collision" width="100%" height="200" style="border:0"></iframe>
<script>
window.addEventListener('message', (event) => {
  if (!event.data || event.data.type !== 'impacts:height') return;
  for (const frame of document.querySelectorAll('iframe')) {
    if (frame.contentWindow === event.source) frame.style.height = event.data.height + 'px';
  }
});
window.heightLog = [];
window.addEventListener('message', (event) => {
  const frame = [...document.querySelectorAll('iframe')].find((f) => f.contentWindow === event.source);
  if (event.data && event.data.type === 'impacts:height') window.heightLog.push({ frame: frame && frame.id, ...event.data });
});
</script>
</body></html>
`;

fs.cpSync(DIST, site, { recursive: true });
fs.writeFileSync(path.join(site, 'course.html'), COURSE_PAGE);
/** Serves the copy of dist/ with the course page instead of dist/ (same base path). */
async function serveCourseSite() {
  if (h.server.root === site) return;
  await h.server.close();
  h.server = await startServer({ root: site, base: BASE_PATH });
}
after(() => fs.rmSync(site, { recursive: true, force: true }));

const frameOf = (calc) => h.page.frames().find((f) => new URL(f.url()).searchParams.get('c') === calc);
const si = (frame, id) =>
  frame.evaluate((id) => parseFloat(document.querySelector(`[data-out="${id}"]`)?.getAttribute('data-si')), id);
const lastHeight = (frameId) =>
  h.page.evaluate((id) => window.heightLog.filter((m) => m.frame === id).at(-1) ?? null, frameId);
const visible = (frame, selector) =>
  frame.evaluate((s) => [...document.querySelectorAll(s)].filter((e) => e.checkVisibility()).length, selector);

async function typeInto(frame, id, text) {
  const field = frame.locator(`[data-in="${id}"]`).first();
  await field.click();
  await field.press('ControlOrMeta+a');
  await field.pressSequentially(text);
}

describe('embedded in a course page', () => {
  test('two calculators compute, resize to their content and keep their own URL state', async () => {
    await serveCourseSite();
    await h.newPage();
    await h.page.goto(h.server.url + 'course.html', { waitUntil: 'load' });
    const bounce = await waitUntil(() => frameOf('restitution'), Boolean, { message: 'restitution frame' });
    const collide = await waitUntil(() => frameOf('collision'), Boolean, { message: 'collision frame' });
    for (const f of [bounce, collide]) await f.waitForSelector('[data-calculator]', { state: 'attached', timeout: 15000 });

    await waitUntil(() => si(bounce, 'e'), (e) => Math.abs(e - 0.5) < 1e-9, { message: 'e = 0.5 in the first frame' });
    await waitUntil(() => si(collide, 'v2f'), (v) => Math.abs(v - 1) < 1e-9, { message: 'v2f = 1 in the second frame' });

    for (const f of [bounce, collide]) {
      assert.equal(await visible(f, '.site-header, .site-footer, .crumbs, [data-share-open], [data-copy-link]'), 0, 'no site chrome');
      assert.equal(await visible(f, 'a[href]'), 1, 'one link only: to the full calculator');
      assert.equal(await visible(f, 'a[data-full-link]'), 1, 'the "open the full calculator" link');
      assert.deepEqual(await f.evaluate(() => [...document.querySelectorAll('[data-notice]')].map((n) => n.textContent)), [], 'embed/show are not unknown parameters');
    }
    assert.ok((await visible(bounce, 'canvas[data-plot]')) >= 1, 'show= absent: plots shown');
    assert.equal(await visible(collide, '.plots, .formulas, .sweep, .goal'), 0, 'show=inputs,results hides plots, formulas and the sweep and design panels, which draw plots');
    assert.equal(await visible(collide, '.notes'), 1, 'the notes go with the results');
    assert.equal(await visible(collide, '.inputs, .results'), 2, 'show=inputs,results shows inputs and results');

    // Heights posted and applied by the parent's script; they follow the content.
    for (const id of ['bounce', 'collide']) {
      const m = await waitUntil(() => lastHeight(id), Boolean, { message: `a height message from #${id}` });
      assert.ok(m.height > 200, `#${id} reports its content height (${m.height})`);
      await waitUntil(() => h.page.evaluate((id) => document.getElementById(id).getBoundingClientRect().height, id),
        (px) => Math.abs(px - m.height) < 1, { message: `#${id} resized to ${m.height}px` });
      const content = await (id === 'bounce' ? bounce : collide).evaluate(() => document.documentElement.scrollHeight);
      assert.ok(Math.abs(content - m.height) <= 1, `#${id}: no scrolling inside the frame (${content} vs ${m.height})`);
    }
    assert.equal((await lastHeight('collide')).calculator, 'collision');
    assert.ok((await lastHeight('collide')).height < (await lastHeight('bounce')).height, 'fewer parts, smaller frame');

    const before = (await lastHeight('bounce')).height;
    await typeInto(bounce, 'hf', 'abc');
    const grown = await waitUntil(() => lastHeight('bounce'), (m) => m.height > before, { message: 'a taller frame with an error message' });
    assert.ok(grown.height > before);
    await typeInto(bounce, 'hf', '0.36');
    await waitUntil(() => si(bounce, 'e'), (e) => Math.abs(e - 0.6) < 1e-9, { message: 'e = 0.6 after editing' });
    await typeInto(collide, 'e', '0');
    await waitUntil(() => si(collide, 'v2f'), (v) => Math.abs(v - 0.5) < 1e-9, { message: 'v2f = 0.5 after editing' });

    // Each frame keeps its own state and stays embedded (its address follows once the edits
    // pause); the course page's URL is untouched.
    const query = (frame) => new URL(frame.url()).searchParams;
    const qa = await waitUntil(() => query(bounce), (q) => q.get('hf') === '0.36', { message: 'hf=0.36 in the first frame' });
    const qb = await waitUntil(() => query(collide), (q) => q.get('e') === '0', { message: 'e=0 in the second frame' });
    assert.equal(qa.get('hf'), '0.36');
    assert.equal(qa.get('embed'), '1');
    assert.equal(qa.get('e'), null, 'the other frame’s edit is not in this one');
    assert.equal(qb.get('e'), '0');
    assert.equal(qb.get('embed'), '1');
    assert.equal(qb.get('show'), 'inputs,results');
    assert.equal(qb.get('hf'), null);
    assert.ok(h.page.url().endsWith('/course.html'), `course page URL unchanged: ${h.page.url()}`);
    assertClose(await si(bounce, 'e'), 0.6, 1e-9, 'first frame unchanged by the second');

    // The full-calculator link opens the current state, not embedded.
    const [full] = await Promise.all([h.context.waitForEvent('page'), bounce.locator('a[data-full-link]').click()]);
    await full.waitForSelector('[data-calculator]', { state: 'attached', timeout: 15000 });
    const qf = new URL(full.url()).searchParams;
    assert.equal(qf.get('c'), 'restitution');
    assert.equal(qf.get('hf'), '0.36');
    assert.equal(qf.get('embed'), null);
    assert.equal(await full.locator('.site-header').isVisible(), true, 'the full page has the site header');
    await full.close();
  });
});

describe('share / embed dialog', () => {
  test('gives the link of the current state and an iframe snippet, with copy buttons', async () => {
    await serveCourseSite();
    await h.open('c=restitution&h0=1&hf=0.25', { permissions: ['clipboard-read', 'clipboard-write'] });
    await h.setInput('hf', '0.36');
    await h.page.locator('[data-share-open]').click();
    const dialog = h.page.locator('dialog.share-dialog');
    await dialog.waitFor({ state: 'visible' });
    const link = await h.page.locator('[data-share="link"]').inputValue();
    assert.equal(link, h.page.url(), 'the link is the current state');
    let snippet = await h.page.locator('[data-share="snippet"]').inputValue();
    const m = snippet.match(/^<iframe src="([^"]+)" title="([^"]+)" width="100%" height="(\d+)"/);
    assert.ok(m, `an iframe snippet: ${snippet}`);
    assert.equal(m[1].replaceAll('&amp;', '&'), `${link}&embed=1`);
    assert.ok(Number(m[3]) >= 400 && Number(m[3]) <= 4000, `a sensible height: ${m[3]}`);

    await h.page.locator('[data-share-part="plots"]').uncheck();
    await h.page.locator('[data-share-part="formulas"]').uncheck();
    snippet = await h.page.locator('[data-share="snippet"]').inputValue();
    const src = snippet.match(/src="([^"]+)"/)[1].replaceAll('&amp;', '&');
    assert.ok(src.endsWith('&embed=1&show=inputs,results'), src);
    assert.ok(Number(snippet.match(/height="(\d+)"/)[1]) < Number(m[3]), 'fewer parts, lower frame');

    await h.page.locator('[data-copy="snippet"]').click();
    await waitUntil(() => h.page.evaluate(() => navigator.clipboard.readText()), (t) => t === snippet, { message: 'snippet copied' });
    await h.page.locator('[data-copy="link"]').click();
    await waitUntil(() => h.page.evaluate(() => navigator.clipboard.readText()), (t) => t === link, { message: 'link copied' });
    await h.page.keyboard.press('Escape');
    await dialog.waitFor({ state: 'hidden' });

    // The snippet's address shows that state, embedded with those parts.
    await h.page.goto(src, { waitUntil: 'load' });
    await h.waitForRoot();
    assertClose(await h.waitSi('e'), 0.6, 1e-9, 'e in the embedded state');
    assert.equal(await h.page.locator('.plots').isVisible(), false);
    assert.equal(await h.page.locator('.site-header').isVisible(), false);
  });
});
