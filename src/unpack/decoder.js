// The decoder of the app's packed wasm (tools/post-build.mjs): the module's split form
// (code_streams.rs) compressed in the LZMA "alone" format (`xz --format=lzma`), unpacked and
// joined by the tiny wasm module built from lib.rs beside this file, which tools/post-build.mjs
// writes into DECODER, a byte per character. Run as a worker by unpack.js (or imported by it
// where no worker starts), and imported by the tests.

const DECODER = '__DECODER__';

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

/** A decoder for an output of `size` bytes, the split form of a module of `wasmSize` bytes (or 0). */
async function unpackerFor(size, wasmSize) {
  const module = Uint8Array.from(DECODER, (c) => c.charCodeAt(0));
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
