// Size and speed benchmark of the release build in dist/ (run after `trunk build --release --offline`).
//   node tools/bench.mjs [--repeat 3] [--iterations 100] [--dist dist] [--only spring-impact] [--startup 7]
//
// 1. gzip size (zlib level 9) of every shipped file, each and in total (the wasm ships
//    LZMA-packed, which gzip does not shrink further: its size is what a visitor downloads).
// 2. For every case in CASES, in headless chromium at 1280x900, at devicePixelRatio 1 and 2, in
//    two views: `top`, the page as opened, and `plots`, scrolled so that its first plot is at
//    the top of the window (a plot off screen is redrawn only when it comes near, so the views
//    differ in the plots an input redraws; each line says how many):
//    - compute + draw: the work an `input` event on the case's input causes until every
//      canvas[data-plot] on or near the screen has redrawn (data-drawn increased), measured inside the page with
//      performance.now(), alternating two values (median, p90): the time from dispatching the
//      event until its reactive updates are done (a message posted after them arrives), plus
//      the duration of the animation frame that draws (window.__impactsFrameStart/End, set by
//      src/ui/frame.rs). The wait for that frame is not work and is not counted; a sample whose
//      frame came before the message counts the whole span from the event to the frame's end.
//      Where the plot worker draws (src/ui/plot_worker.rs), the page hands it the plots at the
//      end of the reactive updates and draws nothing itself: the work ends with the updates.
//    - worker: the time the plot worker spent drawing them (window.__impactsWorkerDraw, median),
//      off the main thread; "-" where the page draws its plots itself.
//    - input to drawn: the wall time from the event to the end of that frame, or with the worker
//      until the page hears that every plot is drawn (includes the wait for the display's next
//      frame, at most one frame period).
//    - busy per input: the main-thread time an input event costs as the user feels it (reactive
//      updates, URL, style, layout, paint): Chrome DevTools Protocol `Performance.getMetrics`
//      TaskDuration summed over 60 input events 40 ms apart, minus the TaskDuration of the same
//      time idle, divided by 60; beside it the same for ThreadTime (CPU time of the main thread,
//      robust when other programs share the cores).
//    - busy per drag frame (cases with `drag`, view `plots`): the same for 60 pointer moves 20 ms
//      apart while dragging the probe cursor of that plot (each move a frame of its own).
//    - floor (without --only, or with --only floor): busy per input, measured the same way, on a page whose input
//      changes one number and nothing else: what any input costs this browser on this machine.
//    Each figure is the median over --repeat runs (the machine may be shared: the load average
//    is printed before and after).
// 3. Startup (--startup N, default 7 loads): the time from navigation until every plot is
//    drawn, on a first visit (fresh context: the wasm is fetched and unpacked; the time spent
//    unpacking is the page's "impacts: unpack wasm" measure) and on a reload (the unpacked copy
//    is kept), medians.
// Adding a case (another chapter's calculator) is one entry in CASES.
import fs from 'node:fs';
import os from 'node:os';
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
const REPEAT = Number(opt('repeat', 3));
const ONLY = opt('only', null);
const STARTUP_LOADS = Number(opt('startup', 7));
const WARMUP = 10;
const DPRS = [1, 2];
// The page as opened (plots below the window are not redrawn until they come near), and scrolled
// to its plots (as many redrawn per input as fit on the screen).
const VIEWS = ['top', 'plots'];
const EVENTS = 60;
const INPUT_GAP_MS = 40;
const DRAG_GAP_MS = 20;
const SIZE_TARGET_KB = 400;

/** A network of n masses with arbitrary connections: a chain 0-1-…-n, n/2 springs
 * between masses far apart in the numbering (so that K is not banded), springs
 * to the ground, and with `damped` dampers on some links (not proportional).
 * Deterministic. The two values differ in the stiffness of the first spring. */
function networkCase(n, damped) {
  let state = 12345;
  const random = () => {
    state = (state * 1103515245 + 12345) % 2147483648;
    return state / 2147483648;
  };
  const pick = () => 1 + Math.floor(random() * n);
  const masses = Array.from({ length: n }, () => 10 * (1 + Math.floor(random() * 9)));
  // The first spring, 0-1, is the one the case edits.
  const links = new Set(['s0-1']);
  const springs = [];
  const add = (list, i, j, value) => {
    const key = `${list === springs ? 's' : 'd'}${Math.min(i, j)}-${Math.max(i, j)}`;
    if (i === j || links.has(key)) return;
    links.add(key);
    list.push(`${i}-${j}:${value}`);
  };
  for (let i = 1; i < n; i++) add(springs, i, i + 1, 10000 + Math.floor(random() * 10000));
  for (let k = 0; k < n / 2; k++) add(springs, pick(), pick(), 2000 + Math.floor(random() * 5000));
  for (let k = 0; k < 5; k++) add(springs, 0, pick(), 30000);
  const dampers = [];
  if (damped) for (let k = 0; k < n / 5; k++) add(dampers, pick(), pick(), 20 + Math.floor(random() * 80));
  const text = (first) => [`0-1:${first}`, ...springs].join(',');
  return {
    query: `c=network&masses=${masses.join(',')}&springs=${encodeURIComponent(text(20000))}&dampers=${encodeURIComponent(dampers.join(','))}&Omega=20`,
    input: 'springs',
    values: [text(20000), text(21000)],
  };
}

// One entry per benchmarked page: the query, the input typed into (two values alternated, in the
// field's display unit), targets at dpr 2, and optionally the plot whose probe cursor is dragged.
const CASES = [
  {
    name: 'spring-impact',
    query: 'c=spring-impact',
    input: 'k',
    values: ['480', '520'],
    target: { latency: 8, busy: 4 },
  },
  {
    name: 'stopping/spring-quadratic',
    query: 'c=stopping&case=spring-quadratic',
    input: 'k',
    values: ['480', '520'],
    drag: 'x-t',
    target: { latency: 8, busy: 8, drag: 6 },
  },
  // The three bar-impact plots over a window of 40 reflections (M changes every plot).
  {
    name: 'bar-impact/40 round trips',
    query: 'c=bar-impact&window=40&t=5ms',
    input: 'M',
    values: ['3.5', '4.5'],
    target: { latency: 8 },
  },
  // Chapter 7: 7 resonance curves × 1000 points × 3 plots + the time response, linear and log axes.
  {
    name: 'forced-vibration',
    query: 'c=forced-vibration',
    input: 'Omega',
    values: ['29', '31'],
    target: { latency: 8 },
  },
  {
    name: 'forced-vibration/log',
    query: 'c=forced-vibration&axes=log',
    input: 'Omega',
    values: ['29', '31'],
    target: { latency: 8 },
  },
  // The same pages with the formulas' working shown (work=1, #26): what it adds per input.
  {
    name: 'spring-impact/work',
    query: 'c=spring-impact&work=1',
    input: 'k',
    values: ['480', '520'],
    target: { latency: 8, busy: 4 },
  },
  {
    name: 'forced-vibration/work',
    query: 'c=forced-vibration&work=1',
    input: 'Omega',
    values: ['29', '31'],
    target: { latency: 8 },
  },
  // A 200-DOF chain: edit → eigen-solve → redraw.
  {
    name: 'modes/200-dof',
    query: `c=modes&masses=${Array(200).fill(1).join(',')}&springs=${Array(201).fill(1000).join(',')}`,
    input: 'springs',
    values: [Array(201).fill(1000).join(','), Array(201).fill(1200).join(',')],
    target: { latency: 50 },
  },
  // Networks of masses, springs and dampers with arbitrary connections (network()
  // below): an edit of a spring recomputes the modes and the 400-point response.
  // 50 masses, dampers not proportional (the state-space solver), every mass drawn.
  {
    name: 'network/50 masses',
    ...networkCase(50, true),
    target: { latency: 50 },
  },
  // 200 masses: the modes (dense eigensolver); the response of the forced mass.
  {
    name: 'network/200 masses',
    ...networkCase(200, false),
    target: { latency: 100 },
  },
  {
    name: 'network/200 masses, dampers',
    ...networkCase(200, true),
    target: { latency: 100 },
  },
  // A 200-point sweep of the quadratic stopping case (one ODE per point) after an input change.
  {
    name: 'stopping/quadratic + sweep',
    query: 'c=stopping&case=spring-quadratic&sweep=R&sweep_from=0.1&sweep_to=10&sweep_scale=log&sweep_out=F_max',
    input: 'k',
    values: ['480', '520'],
    // "Updates within 50 ms of an input change": the wall time, wait for the frame included; the
    // 200 points computed without their plots (issue 27): at most 20 ms of work.
    target: { wall: 50, latency: 20 },
  },
  // Design by target (issue 27): a new target is a new search over 200 points of the range plus
  // the Brent refinement of each crossing (results only), and the goal plot redrawn.
  {
    name: 'stopping/quadratic design',
    query: 'c=stopping&case=spring-quadratic&goal=F_max&goal_vary=R&goal_target=60kN',
    field: '[data-goal-target]',
    plots: 'canvas[data-plot="goal"]',
    values: ['55 kN', '65 kN'],
    target: { latency: 30 },
  },
  {
    name: 'spring-impact/design',
    query: 'c=spring-impact&goal=a_max&goal_vary=k&goal_target=10g',
    field: '[data-goal-target]',
    plots: 'canvas[data-plot="goal"]',
    values: ['9 g', '11 g'],
    target: { latency: 10 },
  },
];

/** The field a case types into: its `field` selector, or the input `[data-in=<input>]`. */
const fieldOf = (c) => c.field ?? `[data-in="${c.input}"]`;
/** The plots a case's input redraws: its `plots` selector, or every plot. */
const plotsOf = (c) => c.plots ?? 'canvas[data-plot]';

const kb = (n) => (n / 1024).toFixed(1);
const pad = (s, n) => String(s).padEnd(n);
const lpad = (s, n) => String(s).padStart(n);
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const median = (xs) => {
  const t = [...xs].sort((a, b) => a - b);
  return t.length % 2 ? t[(t.length - 1) / 2] : (t[t.length / 2 - 1] + t[t.length / 2]) / 2;
};
const loadavg = () => os.loadavg().map((l) => l.toFixed(2)).join(' ');
let failed = false;

// ---------- 1. sizes ----------
if (!fs.existsSync(path.join(DIST, 'index.html'))) {
  console.error(`bench: ${DIST}/index.html missing: run \`trunk build --release --offline\` first`);
  process.exit(2);
}
const walk = (d) => fs.readdirSync(d, { withFileTypes: true }).flatMap((e) => (e.isDirectory() ? walk(path.join(d, e.name)) : [path.join(d, e.name)]));
const shipped = walk(DIST).sort();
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

// ---------- 2. speed ----------
const server = await startServer({ root: DIST, base: '/course/impacts/' });
const browser = await launchBrowser();
console.log(`\nSpeed (headless chromium, viewport 1280x900, median of ${REPEAT} runs; load average ${loadavg()}; ${os.cpus().length} cores)`);

async function openCase(c, dpr) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 900 }, deviceScaleFactor: dpr });
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  await page.goto(`${server.url}?${c.query}`);
  await page.waitForSelector(fieldOf(c), { timeout: 15000 });
  await page.waitForFunction(allPlotsDrawn, null, { timeout: 15000 });
  return { context, page, errors };
}

/** In the page: every plot has been drawn at least once. */
function allPlotsDrawn() {
  const cs = [...document.querySelectorAll('canvas[data-plot]')];
  return cs.length > 0 && cs.every((x) => Number(x.dataset.drawn ?? 0) >= 1);
}

// The work of an input event until every plot has redrawn, and its wall time (inside the page).
async function computeAndDraw(page, c) {
  return page.evaluate(
    async ({ input, values, iter, warmup, plots }) => {
      const el = document.querySelector(input);
      // The plots on or near the screen: one off screen is redrawn only when it comes near.
      const canvases = [...document.querySelectorAll(`${plots}:not([data-offscreen])`)];
      const all = document.querySelectorAll(plots).length;
      const counts = () => canvases.map((x) => Number(x.dataset.drawn ?? 0));
      const idle = () => new Promise((r) => requestAnimationFrame(() => setTimeout(r, 0)));
      const channel = new MessageChannel();
      // A message posted now arrives after every microtask queued so far (the reactive updates).
      const afterMicrotasks = () =>
        new Promise((r) => {
          channel.port1.onmessage = () => r(performance.now());
          channel.port2.postMessage(0);
        });
      const drawn = (before) =>
        new Promise((resolve, reject) => {
          const done = () => counts().every((n, i) => n > before[i]);
          if (done()) return resolve();
          const obs = new MutationObserver(() => {
            if (done()) {
              obs.disconnect();
              clearTimeout(timer);
              resolve();
            }
          });
          const timer = setTimeout(() => {
            obs.disconnect();
            reject(new Error(`plots did not all redraw within 5 s (data-drawn ${JSON.stringify(before)} -> ${JSON.stringify(counts())})`));
          }, 5000);
          for (const c of canvases) obs.observe(c, { attributes: true, attributeFilter: ['data-drawn'] });
        });
      const once = async (value) => {
        const before = counts();
        el.value = value;
        window.__impactsWorkerDraw = undefined;
        const t0 = performance.now();
        el.dispatchEvent(new Event('input', { bubbles: true }));
        const settled = await afterMicrotasks();
        // No plot near the screen: the work ends with the reactive updates.
        if (!canvases.length) return { work: settled - t0, wall: settled - t0 };
        await drawn(before);
        const drawnAt = performance.now();
        const start = window.__impactsFrameStart;
        const end = window.__impactsFrameEnd;
        // Drawn by the plot worker: the frame only hands the plots over, and they are drawn when
        // the worker says so.
        const worker = window.__impactsWorkerDraw;
        // The page hands its plots to the worker as soon as the reactive updates are over.
        if (worker !== undefined) return { work: settled - t0, wall: drawnAt - t0, worker };
        const wallTime = end - t0;
        // If the frame came before the message (a long update can make the frame due first),
        // the updates ended before the frame began: count the whole span, an upper bound.
        if (!(start >= settled)) return { work: end - t0, wall: wallTime, worker };
        return { work: settled - t0 + (end - start), wall: wallTime, worker };
      };
      const work = [];
      const wall = [];
      const worker = [];
      // Start with the value that differs from the field's current text (an unchanged value may not redraw).
      const off = el.value.trim() === values[0] ? 1 : 0;
      let i = 0;
      while (work.length < iter) {
        const r = await once(values[(i + off) % 2]);
        i += 1;
        await idle();
        if (i > warmup) {
          work.push(r.work);
          wall.push(r.wall);
          if (r.worker !== undefined) worker.push(r.worker);
        }
      }
      return { times: work, wall, worker, plots: `${canvases.length} of ${all} plots`, sizes: canvases.map((c) => `${c.width}x${c.height}`) };
    },
    { input: fieldOf(c), values: c.values, iter: ITER, warmup: WARMUP, plots: plotsOf(c) },
  );
}

// Main-thread busy time (ms) during `work()` minus that of as long an idle spell: TaskDuration
// (wall time of the main thread's tasks, as the issue measures it) and ThreadTime (the main
// thread's CPU time, which a loaded machine inflates far less).
async function busyTime(cdp, work) {
  const sample = async () => {
    const { metrics } = await cdp.send('Performance.getMetrics');
    const get = (name) => metrics.find((m) => m.name === name).value;
    return { task: get('TaskDuration'), cpu: get('ThreadTime') };
  };
  const settleMs = 300;
  const t0 = await sample();
  const start = Date.now();
  await work();
  await sleep(settleMs);
  const t1 = await sample();
  const elapsed = Date.now() - start;
  await sleep(elapsed);
  const t2 = await sample();
  const net = (k) => 1000 * (t1[k] - t0[k] - (t2[k] - t1[k]));
  return { task: net('task'), cpu: net('cpu') };
}

// EVENTS input events INPUT_GAP_MS apart, dispatched by the page's own timers.
async function busyPerInput(page, cdp, c) {
  const ms = await busyTime(cdp, () =>
    page.evaluate(
      ({ input, values, events, gap }) =>
        new Promise((resolve) => {
          const el = document.querySelector(input);
          const off = el.value.trim() === values[0] ? 1 : 0;
          let i = 0;
          const step = () => {
            el.value = values[(i + off) % 2];
            el.dispatchEvent(new Event('input', { bubbles: true }));
            i += 1;
            if (i < events) setTimeout(step, gap);
            else resolve();
          };
          setTimeout(step, gap);
        }),
      { input: fieldOf(c), values: c.values, events: EVENTS, gap: INPUT_GAP_MS },
    ),
  );
  return { task: ms.task / EVENTS, cpu: ms.cpu / EVENTS };
}

// EVENTS pointer moves DRAG_GAP_MS apart while the left button holds the probe cursor of c.drag.
async function busyPerDragFrame(page, cdp, c) {
  const canvas = page.locator(`canvas[data-plot="${c.drag}"]`);
  await canvas.scrollIntoViewIfNeeded();
  const box = await canvas.boundingBox();
  const y = box.y + box.height / 2;
  const xAt = (i) => box.x + box.width * (0.25 + 0.35 * Math.abs(((i / 20) % 2) - 1));
  await page.mouse.move(xAt(0), y);
  await page.mouse.down();
  await sleep(200);
  const ms = await busyTime(cdp, async () => {
    const start = Date.now();
    for (let i = 1; i <= EVENTS; i++) {
      await page.mouse.move(xAt(i), y);
      const wait = start + i * DRAG_GAP_MS - Date.now();
      if (wait > 0) await sleep(wait);
    }
  });
  await page.mouse.up();
  return { task: ms.task / EVENTS, cpu: ms.cpu / EVENTS };
}

/**
 * Scrolls the page so that its first plot (of those matching `plots`) is at the top of the window and as many plots as fit
 * are in view, and waits until those that came near the screen are drawn.
 */
async function scrollToPlots(page, plots) {
  await page.evaluate(async (plots) => {
    document.querySelector(plots).closest('figure').scrollIntoView({ block: 'start' });
    const frames = (n) => new Promise((r) => (n ? requestAnimationFrame(() => frames(n - 1).then(r)) : r()));
    await frames(3);
    await new Promise((r) => setTimeout(r, 200));
  }, plots);
}

async function measure(c, dpr, view) {
  const runs = { latency: [], p90: [], wall: [], worker: [], busy: [], busyCpu: [], drag: [], dragCpu: [] };
  let shape = '';
  for (let run = 0; run < REPEAT; run++) {
    const { context, page, errors } = await openCase(c, dpr);
    try {
      if (view === 'plots') await scrollToPlots(page, plotsOf(c));
      const r = await computeAndDraw(page, c);
      const t = [...r.times].sort((a, b) => a - b);
      runs.latency.push(median(t));
      runs.p90.push(t[Math.min(t.length - 1, Math.ceil(0.9 * t.length) - 1)]);
      runs.wall.push(median([...r.wall].sort((a, b) => a - b)));
      if (r.worker.length) runs.worker.push(median([...r.worker].sort((a, b) => a - b)));
      shape = `${r.plots} ${r.sizes[0] ?? ''}`;
      const cdp = await context.newCDPSession(page);
      await cdp.send('Performance.enable');
      const busy = await busyPerInput(page, cdp, c);
      runs.busy.push(busy.task);
      runs.busyCpu.push(busy.cpu);
      if (c.drag && view === 'plots') {
        const drag = await busyPerDragFrame(page, cdp, c);
        runs.drag.push(drag.task);
        runs.dragCpu.push(drag.cpu);
      }
      if (errors.length) console.log(`    page errors: ${errors.slice(0, 3).join(' | ')}`);
    } finally {
      await context.close();
    }
  }
  return {
    latency: median(runs.latency),
    p90: median(runs.p90),
    wall: median(runs.wall),
    worker: runs.worker.length ? median(runs.worker) : null,
    busy: median(runs.busy),
    busyCpu: median(runs.busyCpu),
    drag: runs.drag.length ? median(runs.drag) : null,
    dragCpu: runs.dragCpu.length ? median(runs.dragCpu) : null,
    shape,
    runs,
  };
}

// A page whose input changes one number and nothing else: what any input costs in this browser on
// this machine, the floor under every busy figure above.
const FLOOR_PAGE = `<!doctype html><input data-in="k" value="500"><p>F = <output>0</output> kN</p>
<script>
  const k = document.querySelector('[data-in="k"]');
  const out = document.querySelector('output');
  k.addEventListener('input', () => { out.textContent = Math.sqrt(Number(k.value)).toFixed(4); });
</script>`;

/** Busy per input on FLOOR_PAGE at `dpr` (median of REPEAT runs). */
async function floorBusy(dpr) {
  const runs = [];
  for (let run = 0; run < REPEAT; run++) {
    const context = await browser.newContext({ viewport: { width: 1280, height: 900 }, deviceScaleFactor: dpr });
    try {
      const page = await context.newPage();
      await page.setContent(FLOOR_PAGE);
      await sleep(500);
      const cdp = await context.newCDPSession(page);
      await cdp.send('Performance.enable');
      runs.push((await busyPerInput(page, cdp, { field: '[data-in="k"]', values: ['480', '520'] })).task);
    } finally {
      await context.close();
    }
  }
  return median(runs);
}

/** Startup of the page of case `c`: first visits (each in a fresh context) and reloads. */
async function startup(c) {
  const runs = { first: [], unpack: [], reload: [] };
  for (let i = 0; i < STARTUP_LOADS; i++) {
    const { context, page } = await openCase(c, 1);
    const first = await page.evaluate(() => [performance.now(), performance.getEntriesByName('impacts: unpack wasm')[0]?.duration]);
    runs.first.push(first[0]);
    if (first[1] !== undefined) {
      runs.unpack.push(first[1]);
      // The unpacked copy is written to Cache Storage after the load: wait for it.
      await page.waitForFunction(async () => (await (await caches.open('impacts unpacked wasm')).keys()).length === 1, null, { polling: 100 });
    }
    await page.reload();
    await page.waitForFunction(allPlotsDrawn, null, { timeout: 15000 });
    runs.reload.push(await page.evaluate(() => performance.now()));
    await context.close();
  }
  const ms = (xs) => (xs.length ? `${lpad(median(xs).toFixed(0), 5)} ms` : '      -');
  console.log(`\nStartup (${c.name}, dpr 1, navigation to every plot drawn, median of ${STARTUP_LOADS} loads; load average ${loadavg()})`);
  console.log(`  first visit ${ms(runs.first)}   of which unpacking the wasm ${ms(runs.unpack)} (from the fetch to the last byte)`);
  console.log(`  reload      ${ms(runs.reload)}   (the unpacked wasm kept)`);
}

const verdict = (value, target) => (target === undefined ? '' : value <= target ? ' OK' : ' MISSED');
const fmt = (v) => lpad(v.toFixed(2), 6);

try {
  console.log(
    `  ${pad('case', 28)} ${pad('view', 6)} dpr  ${lpad('compute+draw', 13)} ${lpad('p90', 7)}  ${lpad('worker', 7)}  ${lpad('input→drawn', 13)}  ${lpad('busy/input', 12)} ${lpad('cpu', 6)}  ${lpad('busy/drag frame', 16)} ${lpad('cpu', 6)}` +
      '   (ms; compute+draw on the main thread, worker = drawing in the plot worker; busy = TaskDuration, cpu = ThreadTime of the main thread; targets on busy at dpr 2)',
  );
  for (const c of CASES.filter((c) => !ONLY || c.name === ONLY)) {
    for (const [view, dpr] of VIEWS.flatMap((v) => DPRS.map((d) => [v, d]))) {
      try {
        const r = await measure(c, dpr, view);
        const check = dpr === 2 ? c.target : {};
        const drag = r.drag === null ? `${lpad('-', 16)} ${lpad('-', 6)}` : `${lpad(fmt(r.drag), 10)}${pad(verdict(r.drag, check.drag), 7)}${fmt(r.dragCpu)}`;
        const runs = (xs) => xs.map((b) => b.toFixed(1)).join(' ');
        console.log(
          `  ${pad(c.name, 28)} ${pad(view, 6)} ${lpad(dpr, 3)}  ${lpad(fmt(r.latency), 7)}${pad(verdict(r.latency, check.latency), 6)} ${fmt(r.p90)}  ` +
            `${r.worker === null ? lpad('-', 7) : lpad(fmt(r.worker), 7)}   ` +
            `${lpad(fmt(r.wall), 7)}${pad(verdict(r.wall, check.wall), 7)}  ` +
            `${fmt(r.busy)}${pad(verdict(r.busy, check.busy), 7)}${fmt(r.busyCpu)}  ${drag}   (${r.shape}; busy runs ${runs(r.runs.busy)}` +
            `${r.drag === null ? '' : `; drag runs ${runs(r.runs.drag)}`})`,
        );
      } catch (err) {
        failed = true;
        console.log(`  ${pad(c.name, 28)} ${pad(view, 6)} ${lpad(dpr, 3)}  FAILED: ${String(err.message ?? err).split('\n')[0]}`);
      }
    }
  }
  if (!ONLY || ONLY === 'floor') {
    const floors = [];
    for (const dpr of DPRS) floors.push(`dpr ${dpr} ${(await floorBusy(dpr)).toFixed(2)} ms`);
    console.log(`  floor: busy per input on a page whose input changes one number and nothing else: ${floors.join(', ')}`);
  }
  console.log(`  load average after: ${loadavg()}`);
  if (STARTUP_LOADS > 0) await startup(CASES[0]);
} finally {
  await browser.close();
  await server.close();
}
process.exit(failed ? 1 : 0);
