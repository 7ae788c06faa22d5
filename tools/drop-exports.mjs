// Drops exports the app never uses from the wasm and from wasm-bindgen's JavaScript beside it.
// Leptos pulls in server_fn, whose `browser` feature brings wasm-streams, which exports three
// JavaScript classes (`IntoUnderlyingSource`, `…Sink`, `…ByteSource`) for streaming server
// functions; an app without a server never calls them, but an export keeps its code in the wasm
// however much link-time optimisation and wasm-opt remove.
//
//   import { dropExports, pruneImports } from './drop-exports.mjs';
//   dropExports(wasmBytes, jsText, /pattern/) → { wasm, js, dropped }
//     the exports whose names match, and the glue's top-level statements that use their classes;
//     run wasm-opt afterwards, which then removes the code only they reached.
//   pruneImports(wasmBytes, jsText) → { js, pruned }
//     the glue without the functions it offers the wasm that the wasm no longer imports.
import { parse } from 'acorn';
import { readLeb, leb, sections } from './wasm-sections.mjs';

const EXPORT_SECTION = 7;
const utf8 = new TextDecoder();

export function dropExports(wasm, js, pattern) {
  const dropped = [];
  const parts = [wasm.subarray(0, 8)];
  for (const { id, body } of sections(wasm)) {
    const kept = id === EXPORT_SECTION ? keptExports(body, pattern, dropped) : body;
    parts.push(Uint8Array.from([id, ...leb(kept.length)]), kept);
  }
  // None left to drop means the dependencies changed: the step is then to go, not to pass unseen.
  if (!dropped.length) throw new Error(`drop-exports: no export matches ${pattern}`);
  // The classes' names, as the glue writes them (`IntoUnderlyingSource` for
  // `intounderlyingsource_pull`): every top-level statement that names one goes.
  const program = parse(js, { ecmaVersion: 'latest', sourceType: 'module' });
  const classes = program.body
    .map((node) => (node.type === 'ExportNamedDeclaration' ? node.declaration : null))
    .filter((node) => node?.type === 'ClassDeclaration' && dropped.some((name) => name.includes(node.id.name.toLowerCase())))
    .map((node) => node.id.name);
  const uses = new RegExp(`\\b(?:${classes.join('|')})`);
  let out = '';
  let at = 0;
  for (const node of program.body) {
    if (classes.length && uses.test(js.slice(node.start, node.end))) {
      out += js.slice(at, node.start);
      at = node.end;
    }
  }
  out += js.slice(at);
  for (const name of dropped) {
    if (new RegExp(`\\bwasm\\.${name}\\b`).test(out)) throw new Error(`drop-exports: the glue still calls ${name}`);
  }
  return { wasm: Buffer.concat(parts), js: out, dropped };
}

function keptExports(section, pattern, dropped) {
  const [count, start] = readLeb(section, 0);
  const kept = [];
  let at = start;
  for (let n = 0; n < count; n += 1) {
    const [length, nameAt] = readLeb(section, at);
    const name = utf8.decode(section.subarray(nameAt, nameAt + length));
    const end = readLeb(section, nameAt + length + 1)[1];
    if (pattern.test(name)) dropped.push(name);
    else kept.push(section.subarray(at, end));
    at = end;
  }
  return Buffer.concat([Uint8Array.from(leb(kept.length)), ...kept]);
}

export function pruneImports(wasm, js) {
  const imported = new Set(WebAssembly.Module.imports(new WebAssembly.Module(wasm)).map(({ name }) => name));
  const program = parse(js, { ecmaVersion: 'latest', sourceType: 'module' });
  const getImports = program.body.find((node) => node.type === 'FunctionDeclaration' && node.id.name === '__wbg_get_imports');
  const declaration = getImports?.body.body.find((node) => node.type === 'VariableDeclaration');
  const object = declaration?.declarations[0].init;
  if (object?.type !== 'ObjectExpression') throw new Error('drop-exports: no import object in the glue');
  const unused = object.properties.filter((p) => p.type === 'Property' && p.key.type === 'Identifier' && p.key.name !== '__proto__' && !imported.has(p.key.name));
  let out = js;
  // From the end, so that the earlier offsets stay right; each with its comma.
  for (const property of unused.reverse()) {
    const end = out[property.end] === ',' ? property.end + 1 : property.end;
    out = out.slice(0, property.start) + out.slice(end);
  }
  return { js: out, pruned: unused.length };
}
