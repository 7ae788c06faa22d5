// Shortens the names under which the wasm imports wasm-bindgen's JavaScript functions. wasm-bindgen
// names each import after the function with a 16-digit hash (`__wbg_setAttribute_5a6c…`), written
// once in the wasm's import section and once in the JavaScript that provides it; neither compresses,
// and the names mean nothing to a reader of either file. Renamed to `$a`, `$b`, … in both: 3.5 KB less
// packed wasm and 3.0 KB less gzip JavaScript.
//
//   import { shortenImports } from './short-imports.mjs'; shortenImports(wasmBytes, jsText)
//     → { wasm, js, renamed }
// Only imports of the glue module itself (`./<name>_bg.js`) are renamed, and only names that occur
// in the JavaScript exactly as the key of the function that provides them.

import { leb, readLeb, sections } from './wasm-sections.mjs';

const utf8 = new TextDecoder();
const bytesOf = (text) => [...new TextEncoder().encode(text)];

/** The n-th short name: a … z, A … Z, then two letters and so on. */
function shortName(n) {
  const letters = 'abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ';
  let name = '';
  do {
    name = letters[n % letters.length] + name;
    n = Math.floor(n / letters.length) - 1;
  } while (n >= 0);
  return `$${name}`;
}

const IMPORT_SECTION = 2;

export function shortenImports(wasm, js) {
  const parts = [wasm.subarray(0, 8)];
  const renamed = new Map();
  for (const { id, body } of sections(wasm)) {
    const kept = id === IMPORT_SECTION ? Uint8Array.from(renameImports(body, js, renamed)) : body;
    parts.push(Uint8Array.from([id, ...leb(kept.length)]), kept);
  }
  let text = js;
  for (const [from, to] of renamed) {
    const key = new RegExp(`\\b${from}:`, 'g');
    if ((text.match(key) ?? []).length !== 1) throw new Error(`short-imports: ${from} is not provided once`);
    text = text.replace(key, `${to}:`);
  }
  return { wasm: Buffer.concat(parts), js: text, renamed: renamed.size };
}

function renameImports(section, js, renamed) {
  const glue = /^\.\/[\w-]+_bg\.js$/;
  const [count, start] = readLeb(section, 0);
  const out = leb(count);
  let at = start;
  for (let n = 0; n < count; n += 1) {
    const [moduleLength, moduleAt] = readLeb(section, at);
    const module = utf8.decode(section.subarray(moduleAt, moduleAt + moduleLength));
    const [fieldLength, fieldAt] = readLeb(section, moduleAt + moduleLength);
    const field = utf8.decode(section.subarray(fieldAt, fieldAt + fieldLength));
    const descAt = fieldAt + fieldLength;
    const descEnd = importDescriptorEnd(section, descAt);
    let name = field;
    if (glue.test(module) && /^__wbg_\w+$/.test(field) && js.includes(`${field}:`)) {
      name = shortName(renamed.size);
      renamed.set(field, name);
    }
    out.push(...leb(moduleLength), ...section.subarray(moduleAt, moduleAt + moduleLength));
    const nameBytes = bytesOf(name);
    out.push(...leb(nameBytes.length), ...nameBytes, ...section.subarray(descAt, descEnd));
    at = descEnd;
  }
  return out;
}

/** Where the import descriptor at `at` ends (function, table, memory or global). */
function importDescriptorEnd(section, at) {
  const kind = section[at];
  if (kind === 0) return readLeb(section, at + 1)[1];
  if (kind === 1) return limitsEnd(section, at + 2);
  if (kind === 2) return limitsEnd(section, at + 1);
  if (kind === 3) return at + 3;
  throw new Error(`short-imports: import kind ${kind}`);
}

function limitsEnd(section, at) {
  const flags = section[at];
  let end = readLeb(section, at + 1)[1];
  if (flags & 1) end = readLeb(section, end)[1];
  return end;
}
