// Unpacks the app's wasm. The release build ships it split into code streams (code_streams.rs)
// and compressed in the LZMA "alone" format (`xz --format=lzma`), a quarter smaller than gzip
// makes the module, and the module script of index.html asks `unpackedWasm` for it
// (tools/post-build.mjs). The decoding is decoder.js's, in a worker.
//
// Nothing but the page and this module loads before the page shell is painted (tools/shell.mjs):
// the wasm, the decoder and the app's JavaScript (`preloadModules`) are fetched once it is, so
// that on a slow link they do not compete with that first paint.

/** The decoder module (decoder.js), by its hashed name (tools/post-build.mjs). */
const DECODER_MODULE = new URL('./__DECODER_MODULE__', import.meta.url);

/** The Cache Storage cache of unpacked wasm, one entry per copy of the site. */
const CACHE = 'impacts unpacked wasm';

/**
 * The app's wasm (`wasmSize` bytes) as a `Response` for wasm-bindgen's `init`, from the packed file
 * at `url` (`size` bytes unpacked, the module's split form; `integrity` its hash), fetched once the
 * shell is painted. It is unpacked in a worker (decoder.js), so that the page's own thread stays
 * free to paint and to answer the reader (where no worker starts, the page unpacks it itself). A build is unpacked once:
 * the result is kept in Cache Storage, where the next load finds it (where there is no Cache
 * Storage, as in a page opened from a file, every load unpacks). The page's timeline records which
 * it was: a measure "impacts: unpack wasm" or a mark "impacts: unpacked wasm kept".
 */
export async function unpackedWasm(url, size, wasmSize, integrity) {
  // On a slow link the wasm's download would otherwise compete with the shell's paint, and
  // Lighthouse would count the whole download into the time of the largest paint, which the
  // shell makes.
  await shellPainted();
  const begin = performance.now();
  const fetching = fetch(url, { integrity });
  // It loads while the wasm downloads.
  const worker = startWorker();
  const key = new URL(url, location.href).href;
  const cache = await globalThis.caches?.open(CACHE).catch(() => null);
  const kept = await cache?.match(key).catch(() => undefined);
  if (kept) {
    worker?.terminate();
    fetching.then((response) => response.body?.cancel()).catch(() => {});
    performance.mark('impacts: unpacked wasm kept');
    return kept;
  }
  const response = await fetching;
  if (!response.ok) throw new Error(`${url}: HTTP ${response.status}`);
  const packed = new Uint8Array(await response.arrayBuffer());
  const pieces = [];
  const body = new ReadableStream({
    start(controller) {
      const take = (piece) => {
        pieces.push(piece);
        controller.enqueue(piece);
      };
      const finish = () => {
        controller.close();
        performance.measure('impacts: unpack wasm', { start: begin });
        if (cache) keep(cache, key, wasmResponse(new Blob(pieces)));
      };
      const here = () =>
        import(DECODER_MODULE)
          .then(({ unpackWasm }) => unpackWasm(packed, size, wasmSize))
          .then((wasm) => {
            take(wasm);
            finish();
          }, (error) => controller.error(error));
      if (!worker) return here();
      worker.onmessage = ({ data }) => {
        if (data === null) {
          worker.terminate();
          finish();
        } else if (data.error) {
          controller.error(new Error(data.error));
        } else {
          take(data);
        }
      };
      // A worker that does not start (no module workers): the page unpacks it itself.
      worker.onerror = (event) => {
        event.preventDefault();
        worker.terminate();
        if (pieces.length === 0) here();
        else controller.error(new Error('unlzma: the worker failed'));
      };
      worker.postMessage({ packed, size, wasmSize });
    },
  });
  return wasmResponse(body);
}

/**
 * Resolves once the browser reports the page's first contentful paint (the shell's), so that a
 * request made then starts after that paint, not merely after the frame that will show it (a
 * frame's callbacks run before it is presented: the download then began before the paint in
 * about one Lighthouse run in eight, which counted all of it into the largest paint, 1.1 → 3.5 s).
 * Where paints are not reported, after the next frame; after at most a second in any case
 * (a page that paints nothing yet, as a tab in the background or an embed off screen).
 */
export function shellPainted() {
  painted ??= afterFirstPaint(1000);
  return painted;
}

let painted = null;

/** `shellPainted`, the first time: after at most `limit` ms. */
function afterFirstPaint(limit) {
  return new Promise((painted) => {
    let observer = null;
    const done = () => {
      clearTimeout(timer);
      observer?.disconnect();
      painted();
    };
    const timer = setTimeout(done, limit);
    if (globalThis.PerformanceObserver?.supportedEntryTypes?.includes('paint')) {
      observer = new PerformanceObserver((list) => {
        if (list.getEntriesByName('first-contentful-paint').length) done();
      });
      observer.observe({ type: 'paint', buffered: true });
    } else {
      requestAnimationFrame(() => setTimeout(done, 0));
    }
  });
}

/**
 * Preloads the modules `[url, integrity]` (the app's JavaScript), checked against their hashes as
 * the `<link rel=modulepreload>` that Trunk writes would (tools/post-build.mjs moves those here, to
 * after the shell's paint).
 */
export function preloadModules(modules) {
  for (const [url, integrity] of modules) {
    const link = document.createElement('link');
    link.rel = 'modulepreload';
    link.href = url;
    link.integrity = integrity;
    link.crossOrigin = '';
    document.head.append(link);
  }
}

/** The decoder module as a worker that unpacks, or null where none starts. */
function startWorker() {
  try {
    return new Worker(DECODER_MODULE, { type: 'module' });
  } catch {
    return null;
  }
}

const wasmResponse = (body) => new Response(body, { headers: { 'Content-Type': 'application/wasm' } });

/** Keeps `response` under `key`, in place of earlier builds of the same copy of the site. */
async function keep(cache, key, response) {
  try {
    const site = new URL('./', key).href;
    for (const old of await cache.keys()) {
      if (old.url !== key && new URL('./', old.url).href === site) await cache.delete(old);
    }
    await cache.put(key, response);
  } catch (error) {
    console.warn('the unpacked wasm is not kept:', error?.message ?? error);
  }
}
