// Draws the plots in a worker, off the page's main thread (src/ui/plot_worker.rs). A browser
// that rasterises canvases in software (no GPU, as headless Chromium) spends several
// milliseconds of the page's own frame on every plot it redraws at 2× resolution; a canvas
// handed to a worker (transferControlToOffscreen) is drawn and sent to the screen from there.
//
// This one file is both sides. The page imports it, through the app's wasm-bindgen glue, and
// calls startPlotWorker. The worker runs it as its script: it loads the same glue and the very
// module the page compiled (so nothing is downloaded twice), and draws with the same Rust code.

/**
 * Whether plots are drawn in a worker: the browser can draw a page's canvas from a module
 * worker, and the machine has a core to spare for it. With two cores the worker competes with
 * the page and the compositor: measured in headless Chromium on two cores, `stopping` with six
 * plots in view took 39–46 ms of the main thread per input instead of 27, a drag frame 34
 * instead of 20 (README, Benchmark).
 */
function canDrawInWorker() {
  if (!(navigator.hardwareConcurrency > 2)) return false;
  if (typeof OffscreenCanvas === 'undefined' || typeof OffscreenCanvasRenderingContext2D === 'undefined') return false;
  if (!('transferControlToOffscreen' in HTMLCanvasElement.prototype)) return false;
  // A browser without module workers ignores `type` and never reads it (the bad URL then
  // stops the constructor before any worker starts).
  let modules = false;
  try {
    new Worker('blob://', { get type() { modules = true; return 'module'; } });
  } catch {
    // Expected: the URL is no script.
  }
  return modules;
}

/** The URL of the app's wasm-bindgen glue, which Trunk preloads under a hashed name. */
function glueUrl() {
  return [...document.querySelectorAll('link[rel=modulepreload]')]
    .map((link) => link.href)
    .find((href) => /\/impacts-[0-9a-f]+\.js$/.test(href));
}

/**
 * Page side: starts the plot worker on the compiled wasm `module` and returns it, or null where
 * plots are drawn on the page instead. `onDrawn(id, seq)` hears of every finished draw.
 */
export function startPlotWorker(module, onDrawn) {
  const glue = glueUrl();
  if (!glue || !canDrawInWorker()) return null;
  const worker = new Worker(new URL(import.meta.url), { type: 'module', name: 'plots' });
  worker.onmessage = ({ data }) => {
    // How long the worker drew, for the benchmark (tools/bench.mjs).
    globalThis.__impactsWorkerDraw = data.ms;
    onDrawn(data.id, data.seq);
  };
  worker.onerror = (event) => console.error('plot worker:', event.message ?? event);
  worker.postMessage({ glue, module });
  return worker;
}

if (typeof WorkerGlobalScope !== 'undefined' && globalThis instanceof WorkerGlobalScope) {
  // plotters-canvas checks that the context it draws on is a CanvasRenderingContext2D; a
  // worker's is an OffscreenCanvasRenderingContext2D, which has every method it calls.
  globalThis.CanvasRenderingContext2D = OffscreenCanvasRenderingContext2D;
  let app = null;
  const early = [];
  // Draws asked for while others were drawn: only the latest of each plot is drawn.
  const latest = new Map();
  let draining = false;
  const drain = () => {
    draining = false;
    const begin = performance.now();
    const jobs = [...latest.values()];
    latest.clear();
    const done = [];
    for (const job of jobs) {
      if (job.clear) app.plot_worker_clear(job.id);
      else if (app.plot_worker_draw(job.id, job.numbers, job.strings, job.width, job.height, job.dpr, job.lang)) done.push(job);
    }
    const ms = performance.now() - begin;
    // Told in a task of its own, after this one has sent the new frames to the page.
    setTimeout(() => done.forEach(({ id, seq }) => postMessage({ id, seq, ms })), 0);
  };
  const handle = (message) => {
    if (message.canvas) {
      app.plot_worker_attach(message.id, message.canvas);
    } else if (message.drop) {
      latest.delete(message.id);
      app.plot_worker_drop(message.id);
    } else {
      latest.set(message.id, message);
      if (!draining) {
        draining = true;
        setTimeout(drain, 0);
      }
    }
  };
  globalThis.onmessage = async ({ data }) => {
    if (data.glue) {
      const glue = await import(data.glue);
      await glue.default({ module_or_path: data.module });
      app = glue;
      early.splice(0).forEach(handle);
    } else if (app) {
      handle(data);
    } else {
      early.push(data);
    }
  };
}
