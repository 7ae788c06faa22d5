// The little of the wasm binary format that the build's tools rewrite (tools/short-imports.mjs,
// tools/drop-exports.mjs): LEB128 numbers and the list of sections.

/** The unsigned LEB128 number at `at` of `bytes`: [value, position after it]. */
export function readLeb(bytes, at) {
  let value = 0;
  let shift = 0;
  for (;;) {
    const byte = bytes[at++];
    value += (byte & 0x7f) * 2 ** shift;
    shift += 7;
    if (byte < 0x80) return [value, at];
  }
}

/** The unsigned LEB128 bytes of `value`. */
export function leb(value) {
  const out = [];
  do {
    let byte = value % 128;
    value = Math.floor(value / 128);
    if (value > 0) byte |= 0x80;
    out.push(byte);
  } while (value > 0);
  return out;
}

/** The sections of the module `wasm`, in order: { id, body }. */
export function sections(wasm) {
  if (new TextDecoder().decode(wasm.subarray(0, 4)) !== '\0asm') throw new Error('wasm-sections: not a wasm module');
  const out = [];
  let at = 8;
  while (at < wasm.length) {
    const id = wasm[at];
    const [size, bodyAt] = readLeb(wasm, at + 1);
    out.push({ id, body: wasm.subarray(bodyAt, bodyAt + size) });
    at = bodyAt + size;
  }
  return out;
}
