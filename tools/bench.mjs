// Size and latency benchmark of the release build in dist/ (run after `trunk build --release`).
//   node tools/bench.mjs [--iterations 100] [--dpr 1] [--dist dist]
// 1. gzip size (zlib level 9) of the shipped .wasm, .js and .css, each and in total.
// 2. In headless chromium: time from dispatching an `input` event on [data-in="v0"] to
//    window.__impactsLastDraw after every canvas[data-plot] has redrawn (data-drawn increased),
//    measured inside the page with performance.now(), alternating two values.
import fs from 'node:fs';
import path from 'node:path';
import zlib from 'node:zlib';
import { fileURLToPath } from 'node:url';
import { startServer } from './static-server.mjs';
import { launchBrowser } from './browser.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const args = process.argv.slice(2);
const opt = (name, dflt) => {
  const i = args.indexOf(`--${name}`);
  return i >= 0 && i + 1 < args.length ? args[i + 1] : dflt;
};
const DIST = path.resolve(opt('dist', path.join(here, '..', 'dist')));
const ITER = Number(opt('iterations', 100));
const WARMUP = 10;
const DPR = Number(opt('dpr', 1));
const SIZE_TARGET_KB = 400;
const LATENCY_TARGET_MS = 8;

const CASES = [
  { name: 'spring-impact', query: 'c=spring-impact', input: 'v0', values: ['11.5', '13.5'] },
  { name: 'stopping/spring-quadratic', query: 'c=stopping&case=spring-quadratic', input: 'v0', values: ['11.5', '13.5'] },
  // chapter 3 (developer ch3): the three bar-impact plots over a window of 40 reflections
  { name: 'bar-impact/40 round trips', query: 'c=bar-impact&window=40&t=5ms', input: 'M', values: ['3.5', '4.5'] },
  // ---- chapter 7 (developer ch7): 7 resonance curves x 1000 points x 3 plots + time response; 200-DOF chain ----
  { name: 'forced-vibration', query: 'c=forced-vibration', input: 'Omega', values: ['29', '31'] },
  { name: 'forced-vibration/log', query: 'c=forced-vibration&axes=log', input: 'Omega', values: ['29', '31'] },
  {
    name: 'modes/200-dof',
    query: `c=modes&masses=${Array(200).fill(1).join(',')}&springs=${Array(201).fill(1000).join(',')}`,
    input: 'springs',
    values: [Array(201).fill(1000).join(','), Array(201).fill(1200).join(',')],
    target: 50,
  },
  // ---- end of chapter 7 cases ----
];

const kb = (n) => (n / 1024).toFixed(1);
const pad = (s, n) => String(s).padEnd(n);
const lpad = (s, n) => String(s).padStart(n);
let failed = false;

// ---------- 1. sizes ----------
if (!fs.existsSync(path.join(DIST, 'index.html'))) {
  console.error(`bench: ${DIST}/index.html missing: run \`trunk build --release --offline\` first`);
  process.exit(2);
}
const walk = (d) => fs.readdirSync(d, { withFileTypes: true }).flatMap((e) => (e.isDirectory() ? walk(path.join(d, e.name)) : [path.join(d, e.name)]));
const shipped = walk(DIST).filter((f) => /\.(wasm|js|css)$/.test(f)).sort();
console.log(`Bundle size (${path.relative(process.cwd(), DIST) || '.'}, gzip -9)`);
console.log(`  ${pad('file', 44)} ${lpad('raw KB', 9)} ${lpad('gzip KB', 9)}`);
let totalRaw = 0;
let totalGz = 0;
for (const f of shipped) {
  const buf = fs.readFileSync(f);
  const gz = zlib.gzipSync(buf, { level: 9 }).length;
  totalRaw += buf.length;
  totalGz += gz;
  console.log(`  ${pad(path.relative(DIST, f), 44)} ${lpad(kb(buf.length), 9)} ${lpad(kb(gz), 9)}`);
}
const sizeOk = totalGz <= SIZE_TARGET_KB * 1024;
console.log(`  ${pad('total', 44)} ${lpad(kb(totalRaw), 9)} ${lpad(kb(totalGz), 9)}   target <= ${SIZE_TARGET_KB} KB gzip: ${sizeOk ? 'OK' : 'MISSED'}`);

// ---------- 2. latency ----------
const server = await startServer({ root: DIST, base: '/course/impacts/' });
const browser = await launchBrowser();
console.log(`\nInput -> all plots redrawn (${ITER} iterations after ${WARMUP} warm-up, devicePixelRatio ${DPR}, viewport 1280x900)`);

async function measure(c) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 900 }, deviceScaleFactor: DPR });
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  try {
    await page.goto(`${server.url}?${c.query}`);
    await page.waitForSelector(`[data-in="${c.input}"]`, { timeout: 15000 });
    await page.waitForFunction(
      () => {
        const cs = [...document.querySelectorAll('canvas[data-plot]')];
        return cs.length > 0 && cs.every((x) => Number(x.dataset.drawn ?? 0) >= 1);
      },
      null,
      { timeout: 15000 },
    );
    const r = await page.evaluate(
      async ({ input, values, iter, warmup }) => {
        const el = document.querySelector(`[data-in="${input}"]`);
        const canvases = [...document.querySelectorAll('canvas[data-plot]')];
        const counts = () => canvases.map((x) => Number(x.dataset.drawn ?? 0));
        const idle = () => new Promise((r) => requestAnimationFrame(() => setTimeout(r, 0)));
        const once = (value) =>
          new Promise((resolve, reject) => {
            const before = counts();
            const done = () => {
              const now = counts();
              return now.every((n, i) => n > before[i]) && typeof window.__impactsLastDraw === 'number' && window.__impactsLastDraw >= t0;
            };
            let timer;
            const obs = new MutationObserver(() => {
              if (done()) finish();
            });
            const finish = () => {
              obs.disconnect();
              clearTimeout(timer);
              resolve(window.__impactsLastDraw - t0);
            };
            for (const c of canvases) obs.observe(c, { attributes: true, attributeFilter: ['data-drawn'] });
            timer = setTimeout(() => {
              obs.disconnect();
              reject(new Error(`plots did not all redraw within 5 s (data-drawn ${JSON.stringify(before)} -> ${JSON.stringify(counts())})`));
            }, 5000);
            el.value = value;
            const t0 = performance.now();
            el.dispatchEvent(new Event('input', { bubbles: true }));
            if (done()) finish(); // drew synchronously
          });
        const times = [];
        // Start with the value that differs from the field's current text (an unchanged value may not redraw).
        const off = el.value.trim() === values[0] ? 1 : 0;
        for (let i = 0; i < warmup + iter; i++) {
          const dt = await once(values[(i + off) % 2]);
          if (i >= warmup) times.push(dt);
          await idle();
        }
        return { times, plots: canvases.length, sizes: canvases.map((c) => `${c.width}x${c.height}`) };
      },
      { input: c.input, values: c.values, iter: ITER, warmup: WARMUP },
    );
    const t = [...r.times].sort((a, b) => a - b);
    const q = (p) => t[Math.min(t.length - 1, Math.ceil(p * t.length) - 1)];
    const median = t.length % 2 ? t[(t.length - 1) / 2] : (t[t.length / 2 - 1] + t[t.length / 2]) / 2;
    const target = c.target ?? LATENCY_TARGET_MS;
    const ok = median <= target;
    console.log(
      `  ${pad(c.name, 28)} median ${lpad(median.toFixed(2), 7)} ms   p90 ${lpad(q(0.9).toFixed(2), 7)} ms   max ${lpad(t[t.length - 1].toFixed(2), 7)} ms` +
        `   (${r.plots} plots ${r.sizes.join(' ')})   target median <= ${target} ms: ${ok ? 'OK' : 'MISSED'}`,
    );
    if (errors.length) console.log(`    page errors: ${errors.slice(0, 3).join(' | ')}`);
  } catch (err) {
    failed = true;
    console.log(`  ${pad(c.name, 28)} FAILED: ${String(err.message ?? err).split('\n')[0]}`);
    if (errors.length) console.log(`    page errors: ${errors.slice(0, 3).join(' | ')}`);
  } finally {
    await context.close();
  }
}

try {
  for (const c of CASES) await measure(c);
} finally {
  await browser.close();
  await server.close();
}
process.exit(failed ? 1 : 0);
