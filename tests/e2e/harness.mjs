// Shared fixture for the end-to-end tests (node:test + playwright-core + Debian chromium).
//
//   import { harness } from './harness.mjs';
//   const h = harness();            // registers before/after hooks in the calling test file
//   test('x', async () => { await h.open('c=spring-impact&m=1000'); ... });
//
// One static server (dist/ under a sub-path) and one browser per test file; each `open` gets a
// fresh browser context. After every test the harness fails the test if the page logged a console
// error, threw an uncaught exception, got an HTTP error, or requested anything outside its own
// origin (such requests are also blocked). Environment:
//   E2E_DIST      built site to serve (default <repo>/dist)
//   E2E_BASE      sub-path to mount it under (default /course/impacts/)
//   E2E_HEADED=1  show the browser (needs a display)
//   E2E_SHOTS=0   do not save a screenshot of the last page of each test in tools/out/e2e/
// h.axe() runs axe-core (npm axe-core, injected into the page through the DevTools protocol, which
// the page's Content-Security-Policy does not govern) with the rules of WCAG 2.1 A and AA and the
// best practices, and returns its violations.
import { before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import fs from 'node:fs';
import { fileURLToPath } from 'node:url';
import { startServer } from '../../tools/static-server.mjs';
import { CHROMIUM, CHROMIUM_ARGS, launchBrowser } from '../../tools/browser.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
export const REPO = path.resolve(here, '..', '..');
export const DIST = path.resolve(process.env.E2E_DIST ?? path.join(REPO, 'dist'));
export const BASE_PATH = process.env.E2E_BASE ?? '/course/impacts/';
export const SHOT_DIR = path.join(REPO, 'tools', 'out', 'e2e');
export { CHROMIUM, CHROMIUM_ARGS, launchBrowser };

const ROOT_SELECTOR = '[data-calculator], [data-index], [data-corrections]';
const AXE_SOURCE = fs.readFileSync(path.join(REPO, 'node_modules', 'axe-core', 'axe.min.js'), 'utf8');
/** The rules axe runs: WCAG 2.0 and 2.1, levels A and AA, and its best practices. */
export const AXE_TAGS = ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa', 'best-practice'];
const css = (s) => String(s).replace(/["\\]/g, '\\$&');

/** Relative closeness: |a-b| <= rel*max(|a|,|b|) (or <= abs near zero). */
export function close(actual, expected, rel = 1e-3, abs = 1e-9) {
  return Number.isFinite(actual) && Math.abs(actual - expected) <= Math.max(rel * Math.max(Math.abs(actual), Math.abs(expected)), abs);
}
export function assertClose(actual, expected, rel = 1e-3, what = 'value', abs = 1e-9) {
  assert.ok(close(actual, expected, rel, abs), `${what}: expected ≈ ${expected} (rel ${rel}), got ${actual}`);
}

/** Poll `fn` until `ok(value)` holds (default: truthy) or time out; returns the last value. */
export async function waitUntil(fn, ok = (v) => !!v, { timeout = 5000, interval = 25, message } = {}) {
  const end = Date.now() + timeout;
  let v;
  for (;;) {
    v = await fn();
    if (ok(v)) return v;
    if (Date.now() > end) throw new Error(`${message ?? 'condition'} not met within ${timeout} ms (last value: ${JSON.stringify(v)})`);
    await new Promise((r) => setTimeout(r, interval));
  }
}

export function harness({ rootTimeout = 15000 } = {}) {
  const h = {
    server: null,
    browser: null,
    context: null,
    page: null,
    /** console errors, page errors, HTTP errors and foreign requests of the current page */
    problems: [],
    /** every request URL of the current page */
    requests: [],
    /** requests to another origin that reached the network (the context's route), blocked there */
    routedForeign: [],
    /** every response of the current page: { url, status, type } */
    responses: [],
    /** console messages of the current page: { type, text } */
    console: [],
    /** set by a test to accept some problems, e.g. h.allow(/favicon/) */
    allowed: [],
    booted: null, // null = unknown, true = app mounted once, false = never mounted
  };

  before(async () => {
    h.server = await startServer({ root: DIST, base: BASE_PATH });
    h.browser = await launchBrowser();
  });

  after(async () => {
    await h.context?.close().catch(() => {});
    await h.browser?.close().catch(() => {});
    await h.server?.close().catch(() => {});
  });

  afterEach(async (t) => {
    if (!h.page) return;
    if (process.env.E2E_SHOTS !== '0') {
      fs.mkdirSync(SHOT_DIR, { recursive: true });
      const name = String(t?.name ?? 'test').replace(/[^\w.-]+/g, '_').slice(0, 100);
      const file = path.join(SHOT_DIR, `${path.basename(process.argv[1] ?? 'spec', '.mjs')}--${name}.png`);
      await h.page.screenshot({ path: file, fullPage: true, timeout: 5000 }).catch(() => {});
    }
    const problems = h.unexpectedProblems();
    await h.context?.close().catch(() => {});
    h.context = null;
    h.page = null;
    assert.deepEqual(problems, [], 'page problems (console errors, page errors, HTTP errors, foreign requests)');
  });

  /** Problems not matched by h.allow(...) patterns. */
  h.unexpectedProblems = () => h.problems.filter((p) => !h.allowed.some((re) => re.test(p)));
  h.allow = (re) => h.allowed.push(re);

  /** Open a fresh context + page (closing the previous one) without navigating. */
  h.newPage = async ({ viewport = { width: 1280, height: 900 }, deviceScaleFactor = 1, permissions = [], locale } = {}) => {
    await h.context?.close().catch(() => {});
    h.problems = [];
    h.requests = [];
    h.routedForeign = [];
    h.responses = [];
    h.console = [];
    h.allowed = [];
    const origin = h.server.origin;
    const context = await h.browser.newContext({ viewport, deviceScaleFactor, ...(locale ? { locale } : {}) });
    if (permissions.length) await context.grantPermissions(permissions, { origin });
    // Block (and report) anything that leaves the page's own origin.
    const foreign = (u) => {
      const p = `request outside the origin: ${u}`;
      if (!h.problems.includes(p)) h.problems.push(p);
    };
    await context.route('**/*', (route) => {
      const u = route.request().url();
      if (u.startsWith(origin + '/')) return route.continue();
      h.routedForeign.push(u);
      foreign(u);
      return route.abort('blockedbyclient');
    });
    const page = await context.newPage();
    page.setDefaultTimeout(10000);
    page.on('console', (m) => {
      h.console.push({ type: m.type(), text: m.text() });
      if (m.type() === 'error') h.problems.push(`console.error: ${m.text()}`);
    });
    page.on('pageerror', (e) => h.problems.push(`page error: ${e?.stack ?? e}`));
    page.on('request', (r) => {
      const u = r.url();
      h.requests.push(u);
      if (!/^(data|blob|about):/.test(u) && !u.startsWith(origin + '/')) foreign(u);
    });
    page.on('response', (r) => {
      h.responses.push({ url: r.url(), status: r.status(), type: r.headers()['content-type'] ?? '' });
      if (r.status() >= 400) h.problems.push(`HTTP ${r.status()} for ${r.url()}`);
    });
    page.on('crash', () => h.problems.push('page crashed'));
    h.context = context;
    h.page = page;
    return page;
  };

  /** Absolute URL of `<base>/?<query>` (query may start with '?', may be empty). */
  h.url = (query = '') => {
    const q = String(query).replace(/^\?/, '');
    return h.server.url + (q ? `?${q}` : '');
  };

  /** Wait until the app mounted its root; on failure report what the page logged. */
  h.waitForRoot = async (timeout) => {
    const ms = timeout ?? (h.booted === false ? 3000 : rootTimeout);
    try {
      await h.page.waitForSelector(ROOT_SELECTOR, { state: 'attached', timeout: ms });
      h.booted = true;
    } catch (err) {
      if (h.booted === null) h.booted = false;
      const body = await h.page.evaluate(() => document.body?.innerHTML.slice(0, 400)).catch(() => '?');
      throw new Error(
        `app root (${ROOT_SELECTOR}) did not appear within ${ms} ms at ${h.page.url()}\n` +
          `problems: ${JSON.stringify(h.problems, null, 1)}\nbody: ${body}`,
        { cause: err },
      );
    }
    await h.settle();
  };

  /** Load `<base>/?<query>` in a fresh page and wait for [data-calculator] or [data-index]. */
  h.open = async (query = '', opts = {}) => {
    await h.newPage(opts);
    await h.page.goto(h.url(query), { waitUntil: 'load' });
    await h.waitForRoot();
    return h.page;
  };

  /** Open `?c=<id>&<rest>` and assert that calculator (not the index fallback) is shown. */
  h.openCalc = async (id, rest = '', opts = {}) => {
    const q = `c=${encodeURIComponent(id)}${rest ? '&' + String(rest).replace(/^[?&]/, '') : ''}`;
    await h.open(q, opts);
    const n = await h.page.locator(`section[data-calculator="${css(id)}"]`).count();
    if (n !== 1) {
      const notices = await h.notices().catch(() => []);
      assert.fail(`section[data-calculator="${id}"] not shown for ?${q} (notices: ${JSON.stringify(notices)})`);
    }
    return h.page;
  };

  /** Reload the current page and wait for the root again. */
  h.reload = async () => {
    await h.page.reload({ waitUntil: 'load' });
    await h.waitForRoot();
  };

  /**
   * Let the app react: two animation frames (plots are asked for in one), then until the address
   * bar has followed the last edit (the app writes it once edits pause: <html data-url-pending>)
   * and the plot worker has drawn every plot asked of it (<html data-plots-pending>).
   */
  h.settle = () =>
    h.page.evaluate(
      () =>
        new Promise((r) => {
          const until = performance.now() + 3000;
          // The URL is written and the plot worker has drawn every plot asked of it.
          const root = document.documentElement;
          const urlWritten = () => {
            if (!(root.hasAttribute('data-url-pending') || root.hasAttribute('data-plots-pending')) || performance.now() > until) r();
            else setTimeout(urlWritten, 20);
          };
          requestAnimationFrame(() => requestAnimationFrame(() => setTimeout(urlWritten, 0)));
        }),
    );

  h.$in = (id) => h.page.locator(`[data-in="${css(id)}"]`).first();
  h.$out = (id) => h.page.locator(`[data-out="${css(id)}"]`).first();
  h.$err = (id) => h.page.locator(`[role="alert"][data-err="${css(id)}"]`).first();

  /**
   * Type `text` into the field [data-in=id] as a person would: click, select all, type.
   * For a <select>, choose the option whose value or label is `text`.
   */
  h.setInput = async (id, text) => {
    const el = h.$in(id);
    await el.waitFor({ state: 'visible', timeout: 5000 });
    const tag = await el.evaluate((e) => e.tagName);
    if (tag === 'SELECT') {
      const values = await el.evaluate((e) => [...e.options].map((o) => [o.value, o.textContent.trim()]));
      const hit = values.find(([v, l]) => v === text || l === text);
      assert.ok(hit, `no option ${JSON.stringify(text)} in select [data-in="${id}"]: ${JSON.stringify(values)}`);
      await el.selectOption(hit[0]);
    } else {
      await el.click();
      await el.press('ControlOrMeta+a');
      if (text === '') await el.press('Backspace');
      else await h.page.keyboard.type(String(text));
    }
    await h.settle();
  };

  /** Choose a unit in <select data-unit=id>, by value or label. */
  h.setUnit = async (id, unit) => {
    const el = h.page.locator(`select[data-unit="${css(id)}"]`).first();
    const values = await el.evaluate((e) => [...e.options].map((o) => [o.value, o.textContent.trim()]));
    const hit = values.find(([v, l]) => v === unit || l === unit);
    assert.ok(hit, `no unit ${JSON.stringify(unit)} for [data-unit="${id}"]: ${JSON.stringify(values)}`);
    await el.selectOption(hit[0]);
    await h.settle();
  };

  /** Tick or untick the "massive (∞)" checkbox of input id. */
  h.setMassive = async (id, on = true) => {
    const el = h.page.locator(`input[type=checkbox][data-massive="${css(id)}"]`).first();
    await el.setChecked(on);
    await h.settle();
  };

  /** Current value of [data-in=id] (text field or select). */
  h.value = (id) => h.$in(id).inputValue();

  /** Values of all [data-in] elements: { id: value }. */
  h.values = () =>
    h.page.evaluate(() =>
      Object.fromEntries(
        [...document.querySelectorAll('[data-in]')].map((e) => [e.dataset.in, e.type === 'checkbox' ? String(e.checked) : e.value]),
      ),
    );

  /** data-si of [data-out=id] as a string, or null if the element or the attribute is missing. */
  h.siAttr = (id) =>
    h.page.evaluate((id) => document.querySelector(`[data-out="${CSS.escape(id)}"]`)?.getAttribute('data-si') ?? null, id);

  /** parseFloat of [data-out=id]'s data-si (NaN when absent). */
  h.readSi = async (id) => parseFloat(await h.siAttr(id));

  /** data-value of a non-numeric result [data-out=id] (null when absent). */
  h.readValue = (id) =>
    h.page.evaluate((id) => document.querySelector(`[data-out="${CSS.escape(id)}"]`)?.getAttribute('data-value') ?? null, id);

  /** Poll readSi(id) until `ok(v)` (default: finite) holds. */
  h.waitSi = (id, ok = Number.isFinite, timeout = 5000) =>
    waitUntil(() => h.readSi(id), ok, { timeout, message: `data-si of [data-out="${id}"]` });

  /** All numeric results: { id: data-si string or null }. */
  h.outputs = () =>
    h.page.evaluate(() =>
      Object.fromEntries([...document.querySelectorAll('[data-out]')].map((e) => [e.dataset.out, e.getAttribute('data-si')])),
    );

  /** Text of the error message of input id, or null if there is none (or it is hidden). */
  h.errorText = (id) =>
    h.page.evaluate((id) => {
      const e = document.querySelector(`[role="alert"][data-err="${CSS.escape(id)}"]`);
      if (!e || e.hidden || e.closest('[hidden]')) return null;
      const t = e.textContent.trim();
      return t === '' ? null : t;
    }, id);

  /** Texts of the [data-notice] elements that have text. */
  h.notices = () =>
    h.page.evaluate(() => [...document.querySelectorAll('[data-notice]')].map((e) => e.textContent.trim()).filter(Boolean));

  /** Plot ids of all canvas[data-plot] on the page. */
  h.plots = () => h.page.evaluate(() => [...document.querySelectorAll('canvas[data-plot]')].map((c) => c.dataset.plot));

  /** data-drawn counters of all plots: { plotId: n }. */
  h.drawCounts = () =>
    h.page.evaluate(() =>
      Object.fromEntries([...document.querySelectorAll('canvas[data-plot]')].map((c) => [c.dataset.plot, Number(c.dataset.drawn ?? 0)])),
    );

  /**
   * Scrolls canvas[data-plot=plotId] into view, as a reader would, and waits until it shows the
   * current data: a plot off screen (data-offscreen) is redrawn only when it comes near the screen.
   */
  h.showPlot = async (plotId) => {
    const sel = `canvas[data-plot="${css(plotId)}"]`;
    await h.page.locator(sel).scrollIntoViewIfNeeded();
    await h.page.waitForFunction((s) => !document.querySelector(s)?.hasAttribute('data-offscreen'), sel, { timeout: 5000 });
    // The observer's notice queues the redraw for the next frame: two frames later it is asked
    // for, and done once the plot worker has no plot left to draw.
    await h.page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    await h.page.waitForFunction(() => !document.documentElement.hasAttribute('data-plots-pending'), null, { timeout: 5000 });
  };

  /** Waits until every plot of `plots` has redrawn since the drawCounts `before`, showing each in turn. */
  h.waitRedrawn = async (plots, before, message = 'redrawn') => {
    for (const p of plots) {
      await h.showPlot(p);
      await waitUntil(h.drawCounts, (c) => c[p] > before[p], { message: `${p} ${message}` });
    }
  };

  /**
   * Pixel statistics of canvas[data-plot=plotId], shown and drawn at least once:
   * { width, height, drawn, nonBackground } where background is the colour of pixel (0,0).
   */
  h.canvasStats = async (plotId, timeout = 5000) => {
    const sel = `canvas[data-plot="${css(plotId)}"]`;
    await h.showPlot(plotId);
    await waitUntil(
      () => h.page.evaluate((s) => Number(document.querySelector(s)?.dataset.drawn ?? 0), sel),
      (n) => n >= 1,
      { timeout, message: `${sel} data-drawn >= 1` },
    );
    return h.page.evaluate((s) => {
      const c = document.querySelector(s);
      const out = { width: c.width, height: c.height, drawn: Number(c.dataset.drawn ?? 0), nonBackground: 0 };
      if (!c.width || !c.height) return out;
      // A copy of what the canvas shows (a canvas that the plot worker draws has no context here).
      const copy = new OffscreenCanvas(c.width, c.height).getContext('2d');
      copy.drawImage(c, 0, 0);
      const d = copy.getImageData(0, 0, c.width, c.height).data;
      const [r0, g0, b0, a0] = [d[0], d[1], d[2], d[3]];
      for (let i = 0; i < d.length; i += 4) {
        if (Math.abs(d[i] - r0) + Math.abs(d[i + 1] - g0) + Math.abs(d[i + 2] - b0) + Math.abs(d[i + 3] - a0) > 24) out.nonBackground++;
      }
      return out;
    }, sel);
  };

  /** True when canvas[data-plot=plotId] has been drawn and has at least `minPixels` non-background pixels. */
  h.canvasDrawn = async (plotId, minPixels = 50) => {
    const s = await h.canvasStats(plotId);
    return s.nonBackground >= minPixels;
  };

  /**
   * Occurrences of NaN / undefined / Infinity in the page's visible text and in the data-si /
   * data-value attributes (input fields' own values are not page text).
   */
  h.findNaN = () =>
    h.page.evaluate(() => {
      const bad = /\b(NaN|undefined|Infinity)\b/;
      const found = [];
      const text = document.body.innerText;
      for (const line of text.split('\n')) if (bad.test(line)) found.push(`text: ${line.trim().slice(0, 120)}`);
      for (const e of document.querySelectorAll('[data-si], [data-value]')) {
        for (const a of ['data-si', 'data-value']) {
          const v = e.getAttribute(a);
          if (v !== null && (bad.test(v) || v.trim() === '')) found.push(`${a}="${v}" on [data-out="${e.dataset.out}"]`);
        }
      }
      return found;
    });

  /** True when there is no NaN / undefined / Infinity on the page (see findNaN). */
  h.noNaN = async () => (await h.findNaN()).length === 0;

  /**
   * axe-core's violations on the current page (or inside `frame`): [{ id, impact, help, nodes:
   * [{ target, summary }] }], every rule of AXE_TAGS, none left out.
   */
  h.axe = async (frame = h.page) => {
    if (!(await frame.evaluate(() => typeof window.axe === 'object'))) await frame.evaluate(AXE_SOURCE);
    return frame.evaluate(async (tags) => {
      const result = await window.axe.run(document, { runOnly: { type: 'tag', values: tags }, resultTypes: ['violations'] });
      return result.violations.map((v) => ({
        id: v.id,
        impact: v.impact,
        help: v.help,
        nodes: v.nodes.map((n) => ({ target: n.target.join(' '), summary: n.failureSummary })),
      }));
    }, AXE_TAGS);
  };

  /** The current page's query as URLSearchParams. */
  h.query = () => new URL(h.page.url()).searchParams;

  h.historyLength = () => h.page.evaluate(() => history.length);

  /** Save a screenshot of the current page in tools/out/e2e/<name>.png; returns the path. */
  h.screenshot = async (name) => {
    fs.mkdirSync(SHOT_DIR, { recursive: true });
    const file = path.join(SHOT_DIR, `${name}.png`);
    await h.page.screenshot({ path: file, fullPage: true });
    return file;
  };

  return h;
}
