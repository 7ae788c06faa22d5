// "No data leaves your browser", enforced by the browser: the build writes a Content-Security-Policy
// <meta> into index.html (tools/post-build.mjs) that allows nothing from another origin. With it the
// page loads, computes, draws, works offline and inside an iframe of a course page on another
// origin; a request, a script, a style, an image or a frame from another origin injected into the
// page is refused (a securitypolicyviolation event, and no request leaves), and so is an inline
// script that the policy does not name by its hash.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import crypto from 'node:crypto';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { harness, BASE_PATH, DIST, waitUntil, assertClose } from './harness.mjs';
import { startServer } from '../../tools/static-server.mjs';

const h = harness();
const FOREIGN = 'https://example.org';

/** The policy of the built index.html, as { directive: [sources] }. */
function builtPolicy() {
  const index = fs.readFileSync(path.join(DIST, 'index.html'), 'utf8');
  const m = index.match(/<meta http-equiv="?Content-Security-Policy"? content="([^"]+)">/i);
  assert.ok(m, 'index.html has a Content-Security-Policy <meta>');
  assert.ok(index.indexOf(m[0]) < index.search(/<link|<script/), 'the policy comes before every script and style');
  return {
    index,
    directives: Object.fromEntries(
      m[1].split(';').map((d) => d.trim().split(/\s+/)).filter((d) => d[0]).map(([name, ...sources]) => [name, sources]),
    ),
  };
}

/** The violations the page has seen, collected from the start of the page by an init script. */
const violations = () => h.page.evaluate(() => window.__violations ?? []);
const collectViolations = (page) =>
  page.addInitScript(() => {
    window.__violations = [];
    document.addEventListener('securitypolicyviolation', (e) =>
      window.__violations.push({ directive: e.effectiveDirective, blocked: e.blockedURI }),
    );
  });

describe('the Content-Security-Policy', () => {
  test('the build writes a strict policy: own origin only, the inline scripts and styles by their hashes', () => {
    const { index, directives } = builtPolicy();
    assert.deepEqual(directives['default-src'], ["'none'"]);
    const hash = (text) => `'sha256-${crypto.createHash('sha256').update(text, 'utf8').digest('base64')}'`;
    const scripts = [...index.matchAll(/<script(?![^>]*\bsrc=)[^>]*>([\s\S]*?)<\/script>/g)].map((m) => m[1]);
    assert.equal(scripts.length, 2, 'two inline scripts: the page shell and the module script');
    assert.deepEqual(directives['script-src'].sort(), ["'self'", "'wasm-unsafe-eval'", ...scripts.map(hash)].sort());
    const styles = [...index.matchAll(/<style[^>]*>([\s\S]*?)<\/style>/g)].map((m) => m[1]);
    assert.ok(styles.length > 0, 'the stylesheets are inline');
    assert.deepEqual(directives['style-src'].sort(), ["'self'", ...styles.map(hash)].sort());
    for (const name of ['connect-src', 'worker-src', 'font-src', 'manifest-src']) {
      assert.deepEqual(directives[name], ["'self'"], name);
    }
    assert.deepEqual(directives['img-src'], ["'self'", 'data:']);
    for (const name of ['frame-src', 'object-src', 'base-uri', 'form-action']) assert.deepEqual(directives[name], ["'none'"], name);
    const everything = Object.values(directives).flat();
    for (const loose of ["'unsafe-inline'", "'unsafe-eval'", '*', 'http:', 'https:', 'blob:']) {
      assert.ok(!everything.includes(loose), `no ${loose}`);
    }
  });

  test('with it the page loads, computes and draws, and refuses whatever comes from another origin', async () => {
    await h.newPage();
    await collectViolations(h.page);
    // The browser's own refusals are logged as console errors, and the requests it refuses are
    // reported (and failed, "csp") before any leaves: expected here, and only these.
    h.allow(/Content Security Policy|Refused to/);
    h.allow(new RegExp(`request outside the origin: ${FOREIGN.replaceAll('.', '\\.')}/`));
    const failed = [];
    h.page.on('requestfailed', (r) => failed.push({ url: r.url(), reason: r.failure()?.errorText }));
    await h.page.goto(h.url('c=spring-impact&m=1000&v0=10km/h&k=500N/mm'), { waitUntil: 'load' });
    await h.waitForRoot();
    assertClose(await h.waitSi('F_max'), 62113.2, 1e-4, 'F_max');
    for (const plot of await h.plots()) assert.ok(await h.canvasDrawn(plot), `${plot} drawn`);
    assert.deepEqual(await violations(), [], 'the page itself needs nothing the policy refuses');

    const outcome = await h.page.evaluate(async (foreign) => {
      const settled = (promise) => Promise.race([promise, new Promise((r) => setTimeout(() => r('timeout'), 3000))]);
      const loaded = (el) => settled(new Promise((r) => { el.onload = () => r('loaded'); el.onerror = () => r('error'); }));
      const fetched = await fetch(`${foreign}/collect?data=1`).then(() => 'fetched', () => 'refused');
      navigator.sendBeacon(`${foreign}/beacon`, 'data');
      const image = new Image();
      const imageLoad = loaded(image);
      image.src = `${foreign}/pixel.png`;
      const script = Object.assign(document.createElement('script'), { src: `${foreign}/x.js` });
      const scriptLoad = loaded(script);
      document.head.append(script);
      const style = Object.assign(document.createElement('link'), { rel: 'stylesheet', href: `${foreign}/x.css` });
      const styleLoad = loaded(style);
      document.head.append(style);
      const frame = Object.assign(document.createElement('iframe'), { src: `${foreign}/frame.html` });
      document.body.append(frame);
      const inline = Object.assign(document.createElement('script'), { textContent: 'window.__inlineRan = true' });
      document.head.append(inline);
      return { fetched, image: await imageLoad, script: await scriptLoad, style: await styleLoad, inlineRan: window.__inlineRan === true };
    }, FOREIGN);
    assert.equal(outcome.fetched, 'refused', 'fetch');
    assert.equal(outcome.image, 'error', 'image');
    assert.equal(outcome.script, 'error', 'script');
    assert.equal(outcome.style, 'error', 'style');
    assert.equal(outcome.inlineRan, false, 'an injected inline script does not run');
    const seen = await waitUntil(violations, (v) => ['frame-src', 'script-src-elem', 'style-src-elem', 'img-src', 'connect-src'].every((d) => v.some((x) => x.directive === d)), {
      message: 'a securitypolicyviolation for each kind of request',
    });
    assert.ok(seen.filter((v) => v.directive === 'connect-src' && v.blocked.startsWith(FOREIGN)).length >= 2, `fetch and beacon refused: ${JSON.stringify(seen)}`);
    assert.ok(seen.some((v) => v.directive === 'script-src-elem' && v.blocked === 'inline'), 'the inline script refused');
    assert.deepEqual(h.routedForeign, [], 'no request left the page: the browser refused them');
    for (const u of h.requests.filter((u) => u.startsWith(FOREIGN))) {
      assert.ok(failed.some((f) => f.url === u && f.reason === 'csp'), `${u} refused by the policy: ${JSON.stringify(failed)}`);
    }
  });

  test('with it the page works offline', async () => {
    await h.open('c=restitution&h0=1&hf=0.25');
    await collectViolations(h.page);
    await h.page.waitForSelector('[data-offline="ready"]', { timeout: 15000 });
    const port = h.server.port;
    await h.server.close();
    try {
      await h.reload();
      assertClose(await h.waitSi('e'), 0.5, 1e-9, 'e offline');
      await h.setInput('hf', '0.36');
      await waitUntil(() => h.readSi('e'), (e) => Math.abs(e - 0.6) < 1e-9, { message: 'e = 0.6 offline' });
      assert.ok(await h.canvasDrawn((await h.plots())[0]), 'drawn offline');
      assert.deepEqual(await violations(), []);
    } finally {
      h.server = await startServer({ root: DIST, base: BASE_PATH, port });
    }
  });

  test('with it the page works in an iframe of a course page on another origin', async () => {
    // The course page is served by another server (another port: another origin), in a context of
    // its own without the harness's rule that blocks whatever is not the app's origin.
    const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'impacts-course-'));
    const app = h.url('c=restitution&h0=1&hf=0.25&embed=1');
    fs.writeFileSync(
      path.join(dir, 'index.html'),
      `<!DOCTYPE html><html lang="en"><head><meta charset="utf-8"><title>Course</title><link rel="icon" href="data:,"></head><body>
<iframe id="calc" src="${app}" title="Restitution" width="600" height="300"></iframe>
<script>window.heights = []; addEventListener('message', (e) => { if (e.data && e.data.type === 'impacts:height') heights.push(e.data.height); });</script>
</body></html>`,
    );
    const course = await startServer({ root: dir, base: '/lesson/' });
    const context = await h.browser.newContext();
    const errors = [];
    try {
      const page = await context.newPage();
      page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
      page.on('pageerror', (e) => errors.push(String(e)));
      await collectViolations(page);
      await page.goto(course.url, { waitUntil: 'load' });
      assert.notEqual(new URL(course.url).origin, new URL(app).origin, 'two origins');
      const frame = await waitUntil(() => page.frames().find((f) => f.url().startsWith(app.split('?')[0])), Boolean, { message: 'the frame' });
      await frame.waitForSelector('[data-calculator]', { state: 'attached', timeout: 15000 });
      const e = await waitUntil(() => frame.evaluate(() => parseFloat(document.querySelector('[data-out="e"]')?.getAttribute('data-si'))), (v) => Math.abs(v - 0.5) < 1e-9, { message: 'e in the frame' });
      assertClose(e, 0.5, 1e-9);
      await waitUntil(() => frame.evaluate(() => Number(document.querySelector('canvas[data-plot]')?.dataset.drawn ?? 0)), (n) => n >= 1, { message: 'a plot drawn in the frame' });
      await waitUntil(() => page.evaluate(() => window.heights.length), (n) => n >= 1, { message: 'the height posted to the course page' });
      assert.deepEqual(await frame.evaluate(() => window.__violations), [], 'nothing refused in the frame');
      assert.deepEqual(errors, [], 'no errors');
    } finally {
      await context.close();
      await course.close();
      fs.rmSync(dir, { recursive: true, force: true });
    }
  });
});
