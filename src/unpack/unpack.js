// Unpacks the app's wasm. The release build ships it split into code streams (code_streams.rs)
// and compressed in the LZMA "alone" format (`xz --format=lzma`), a quarter smaller than gzip
// makes the module, and the module script of index.html asks `unpackedWasm` for it
// (tools/post-build.mjs). The decoder is the tiny wasm module built from lib.rs beside this file;
// tools/post-build.mjs writes it into DECODER, in base64.

const DECODER = '__DECODER__';

/** The Cache Storage cache of unpacked wasm, one entry per copy of the site. */
const CACHE = 'impacts unpacked wasm';

/** The decoder's failures (lib.rs, `Failure`), by their codes. */
const FAILURES = {
  [-1]: 'bad properties byte',
  [-2]: 'bad range-coder start',
  [-3]: 'the header records another size',
  [-4]: 'a distance beyond the start',
  [-5]: 'the stream ended early',
  [-6]: 'the stream is cut short',
  [-7]: 'not started',
  [-8]: 'the streams do not join into a module of that size',
};

/**
 * The app's wasm (`wasmSize` bytes) as a `Response` for wasm-bindgen's `init`, from the packed file
 * at `url` (`size` bytes unpacked, the module's split form; `integrity` its hash). It is unpacked
 * in a worker (this module, started as one), so that the page's own thread stays free to paint and
 * to answer the reader (where no worker starts, the page unpacks it itself). A build is unpacked once:
 * the result is kept in Cache Storage, where the next load finds it (where there is no Cache
 * Storage, as in a page opened from a file, every load unpacks). The page's timeline records which
 * it was: a measure "impacts: unpack wasm" or a mark "impacts: unpacked wasm kept".
 */
export async function unpackedWasm(url, size, wasmSize, integrity) {
  // Started at once: it loads while the wasm downloads.
  const worker = startWorker();
  // The page shell is painted first (tools/shell.mjs): on a slow link the wasm's download would
  // otherwise start before that paint and compete with it, and Lighthouse would count the whole
  // download into the time of the largest paint, which the shell makes.
  await shellPainted();
  const begin = performance.now();
  const fetching = fetch(url, { integrity });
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
        unpackWasm(packed, size, wasmSize).then((wasm) => {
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
 * Where paints are not reported, after the next frame; after at most `limit` ms in any case
 * (a page that paints nothing yet, as a tab in the background or an embed off screen).
 */
function shellPainted(limit = 1000) {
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

/** This module as a worker that unpacks (see the end of the module), or null where none starts. */
function startWorker() {
  try {
    return new Worker(import.meta.url, { type: 'module' });
  } catch {
    return null;
  }
}

/** The bytes the LZMA-alone stream `packed` unpacks to, `size` of them. */
export async function unlzma(packed, size) {
  const unpacker = await unpackerFor(size, 0);
  unpacker.start(packed);
  return unpacker.decodeTo(size).slice();
}

/** The module of `wasmSize` bytes whose split form the LZMA-alone stream `packed` unpacks to (`size` bytes). */
export async function unpackWasm(packed, size, wasmSize) {
  const unpacker = await unpackerFor(size, wasmSize);
  unpacker.start(packed);
  unpacker.decodeTo(size);
  return unpacker.join().slice();
}

const wasmResponse = (body) => new Response(body, { headers: { 'Content-Type': 'application/wasm' } });

/** A decoder for an output of `size` bytes, the split form of a module of `wasmSize` bytes (or 0). */
async function unpackerFor(size, wasmSize) {
  const module = Uint8Array.from(atob(DECODER), (c) => c.charCodeAt(0));
  const { instance } = await WebAssembly.instantiate(module);
  const { memory, prepare, start, decode_to: decodeToLimit, join } = instance.exports;
  const check = (result) => {
    if (result < 0) throw new Error(`unlzma: ${FAILURES[result] ?? result}`);
    return result;
  };
  let output = null;
  let joined = null;
  return {
    /** How many bytes are unpacked. */
    done: 0,
    start(packed) {
      const at = prepare(packed.length, size, wasmSize);
      if (at === 0) throw new Error('unlzma: no memory for the output');
      new Uint8Array(memory.buffer, at, packed.length).set(packed);
      check(start());
      output = new Uint8Array(memory.buffer, at + packed.length, size);
      joined = new Uint8Array(memory.buffer, at + packed.length + size, wasmSize);
    },
    /** The output unpacked so far, at least up to `limit` bytes or to its end (a view). */
    decodeTo(limit) {
      this.done = check(decodeToLimit(Math.min(limit, size)));
      return output.subarray(0, this.done);
    },
    /** The module the whole output is the split form of (a view). */
    join() {
      check(join());
      return joined;
    },
  };
}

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

// Started as a worker by `unpackedWasm`: unpacks what it is sent and sends back the module, then
// null (or an error's message).
if (typeof WorkerGlobalScope !== 'undefined' && globalThis instanceof WorkerGlobalScope) {
  globalThis.onmessage = ({ data: { packed, size, wasmSize } }) =>
    unpackWasm(packed, size, wasmSize).then(
      (wasm) => {
        postMessage(wasm, [wasm.buffer]);
        postMessage(null);
      },
      (error) => postMessage({ error: error.message }),
    );
}
