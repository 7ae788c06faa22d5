// Trunk's post-build hook (see Trunk.toml), on the staging dist:
//  1. puts the page shell painted before the wasm runs into index.html (tools/shell.mjs);
//  2. moves the stylesheets into index.html;
//  3. in release builds, drops the wasm's unused exports (tools/drop-exports.mjs) and optimises it
//     again, shortens the names of the wasm's imports (tools/short-imports.mjs), then
//     minifies the JavaScript with terser and writes the new integrity
//     hashes into index.html (Trunk 0.21's own minifier gives up on wasm-bindgen's module and
//     ships it as it is: 9.7 KB gzip instead of 7.4);
//  4. in release builds, packs the wasm: its code split into streams of one kind each
//     (src/unpack/code_streams.rs, by the `wasm-split` program built natively from src/unpack),
//     then LZMA (`xz`). The page's module script gets it from `unpackedWasm`
//     (src/unpack/unpack.js, shipped minified beside it, with the decoder module built from
//     src/unpack/lib.rs inside), which unpacks and joins it once per build;
//  5. in release builds, writes the page's Content-Security-Policy into index.html as a <meta>
//     (tools/csp.mjs): everything from the page's own origin only, the inline scripts and
//     styles by their hashes;
//  6. writes the service worker (tools/sw-gen.mjs), last, so that it lists the final files, and
//     in release builds minifies it too.
//
//   node tools/post-build.mjs [dir]   dir defaults to $TRUNK_STAGING_DIR; minifies and packs
//                                     when $TRUNK_PROFILE is "release"
import { execFileSync } from 'node:child_process';
import crypto from 'node:crypto';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { minify } from 'terser';
import { shellScript } from './shell.mjs';
import { writePolicy } from './csp.mjs';
import { shortenImports } from './short-imports.mjs';
import { dropExports, pruneImports } from './drop-exports.mjs';
import { siteFiles, WORKER, writeWorker } from './sw-gen.mjs';

const integrity = (bytes) => `sha384-${crypto.createHash('sha384').update(bytes).digest('base64')}`;

/** `text` minified; `module` for ES modules, else a classic script (the worker). */
const minified = async (text, module) => (await minify(text, { module, compress: true, mangle: true })).code;

/** Minifies every script of `dir` but the worker in place; index.html's integrity attributes follow. */
async function minifyScripts(dir) {
  const indexPath = path.join(dir, 'index.html');
  let index = fs.readFileSync(indexPath, 'utf8');
  const scripts = siteFiles(dir).filter((rel) => rel.endsWith('.js') && rel !== WORKER);
  for (const rel of scripts) {
    const file = path.join(dir, rel);
    const before = fs.readFileSync(file);
    const code = await minified(before.toString('utf8'), true);
    const oldHash = integrity(before);
    if (!index.includes(oldHash)) throw new Error(`post-build: index.html has no integrity for ${rel}`);
    fs.writeFileSync(file, code);
    index = index.replaceAll(oldHash, integrity(Buffer.from(code, 'utf8')));
    console.log(`post-build: ${rel} ${before.length} → ${Buffer.byteLength(code)} bytes`);
  }
  fs.writeFileSync(indexPath, index);
}

/**
 * Rewrites the wasm of `dir` and wasm-bindgen's JavaScript beside it by `change(wasm, js)` →
 * { wasm, js, report }; index.html's integrity attributes follow.
 */
function rewriteWasmAndGlue(dir, change) {
  const indexPath = path.join(dir, 'index.html');
  let index = fs.readFileSync(indexPath, 'utf8');
  const [wasm] = siteFiles(dir).filter((rel) => rel.endsWith('_bg.wasm'));
  const glue = wasm?.replace(/_bg\.wasm$/, '.js');
  if (!wasm || !fs.existsSync(path.join(dir, glue))) throw new Error('post-build: no wasm with its JavaScript');
  const wasmBefore = fs.readFileSync(path.join(dir, wasm));
  const jsBefore = fs.readFileSync(path.join(dir, glue));
  const { wasm: wasmAfter, js, report } = change(wasmBefore, jsBefore.toString('utf8'));
  const jsAfter = Buffer.from(js, 'utf8');
  for (const [before, after, rel] of [[wasmBefore, wasmAfter, wasm], [jsBefore, jsAfter, glue]]) {
    if (!index.includes(integrity(before))) throw new Error(`post-build: index.html has no integrity for ${rel}`);
    index = index.replaceAll(integrity(before), integrity(after));
    fs.writeFileSync(path.join(dir, rel), after);
  }
  fs.writeFileSync(indexPath, index);
  console.log(`post-build: ${report}, ${wasmBefore.length} → ${wasmAfter.length} bytes`);
}

/**
 * Drops wasm-streams' exports (tools/drop-exports.mjs), then optimises the wasm again as Trunk did
 * (wasm-opt with the level and parameters of index.html's rust link), so that the code only they
 * reached goes: 1.3 KB less packed (build of 2026-12-22). The glue loses their classes and the
 * functions for the imports that went with that code.
 */
function dropUnusedExports(dir) {
  const link = fs.readFileSync(path.join(ROOT, 'index.html'), 'utf8').match(/<link data-trunk rel="rust"[^>]*>/)?.[0] ?? '';
  const level = link.match(/data-wasm-opt="(\w+)"/)?.[1];
  const params = link.match(/data-wasm-opt-params="([^"]*)"/)?.[1].split(/\s+/).filter(Boolean) ?? [];
  if (!level) throw new Error('post-build: index.html\'s rust link has no data-wasm-opt');
  rewriteWasmAndGlue(dir, (wasm, js) => {
    const { wasm: fewer, js: trimmed, dropped } = dropExports(wasm, js, /^(__wbg_)?intounderlying/);
    const file = path.join(ROOT, 'target', 'drop-exports.wasm');
    fs.mkdirSync(path.dirname(file), { recursive: true });
    fs.writeFileSync(file, fewer);
    execFileSync(path.join(ROOT, 'node_modules', '.bin', 'wasm-opt'), [`-O${level}`, ...params, file, '-o', file], { stdio: 'inherit' });
    const optimised = fs.readFileSync(file);
    fs.rmSync(file);
    const { js: pruned, pruned: imports } = pruneImports(optimised, trimmed);
    return { wasm: optimised, js: pruned, report: `${dropped.length} unused exports and ${imports} imports dropped` };
  });
}

/** Shortens the wasm's import names in it and in its JavaScript (tools/short-imports.mjs). */
function shortenWasmImports(dir) {
  rewriteWasmAndGlue(dir, (wasm, js) => {
    const shortened = shortenImports(wasm, js);
    return { ...shortened, report: `${shortened.renamed} wasm imports renamed` };
  });
}

const ROOT = path.join(path.dirname(fileURLToPath(import.meta.url)), '..');
const UNPACK = path.join(ROOT, 'src', 'unpack');

/** The split form of the module `wasm` (src/unpack/code_streams.rs), by the native `wasm-split`. */
function splitCode(wasm) {
  const target = path.join(ROOT, 'target', 'unpack');
  execFileSync('cargo', ['build', '--release', '--quiet', '--bin', 'wasm-split', '--manifest-path', path.join(UNPACK, 'Cargo.toml')], {
    stdio: 'inherit',
    env: { ...process.env, CARGO_TARGET_DIR: target },
  });
  const out = `${wasm}.split`;
  execFileSync(path.join(target, 'release', 'wasm-split'), [wasm, out], { stdio: 'inherit' });
  const split = fs.readFileSync(out);
  fs.rmSync(out);
  return split;
}

/** The decoder module (src/unpack/lib.rs), built for the browser and optimised by wasm-opt. */
function buildDecoder() {
  const target = path.join(ROOT, 'target', 'unpack');
  execFileSync('cargo', ['build', '--release', '--quiet', '--lib', '--target', 'wasm32-unknown-unknown', '--manifest-path', path.join(UNPACK, 'Cargo.toml')], {
    stdio: 'inherit',
    env: { ...process.env, CARGO_TARGET_DIR: target },
  });
  const built = path.join(target, 'wasm32-unknown-unknown', 'release', 'unpack.wasm');
  const optimised = path.join(target, 'unpack.opt.wasm');
  execFileSync(path.join(ROOT, 'node_modules', '.bin', 'wasm-opt'), ['-O3', '--enable-bulk-memory', built, '-o', optimised], { stdio: 'inherit' });
  return fs.readFileSync(optimised);
}

/** `text` with `from` replaced by `to`, which must be there exactly once. */
function replaceOnce(text, from, to, what) {
  const at = text.indexOf(from);
  if (at < 0 || text.indexOf(from, at + 1) >= 0) throw new Error(`post-build: not exactly one ${what}`);
  return text.slice(0, at) + to + text.slice(at + from.length);
}

/**
 * Replaces the wasm of `dir` by its packed copy `<name>.lzma` (the split form, LZMA-packed), drops
 * Trunk's preloads of the wasm and of the app's JavaScript, and points index.html's module script
 * at the packed copy, through the unpacking module `unpack-<hash>.js` (preloaded in their place),
 * which runs the decoder module `decoder-<hash>.js` as a worker.
 */
async function packWasm(dir) {
  const indexPath = path.join(dir, 'index.html');
  let index = fs.readFileSync(indexPath, 'utf8');
  const wasms = siteFiles(dir).filter((rel) => rel.endsWith('.wasm'));
  if (wasms.length !== 1) throw new Error(`post-build: expected one .wasm, found ${wasms.join(', ')}`);
  const [wasm] = wasms;
  const bytes = fs.readFileSync(path.join(dir, wasm));
  const split = splitCode(path.join(dir, wasm));
  // The most thorough preset: packing takes a few seconds, unpacking is no slower for it.
  // lc=2 (literals coded in the context of the previous byte's top two bits) and pb=0 (no
  // position alignment: the streams are byte streams) pack the split form 1.6 KB smaller than
  // the preset's lc=3, pb=2. Split, the app's wasm packed to 407.3 KB instead of 426.9 (build of
  // 2026-12-22, wasm-opt -Os).
  const packed = execFileSync('xz', ['--format=lzma', '--lzma1=preset=9e,lc=2,lp=0,pb=0', '--stdout'], { input: split, maxBuffer: 1 << 26 });
  const packedName = `${wasm}.lzma`;
  fs.writeFileSync(path.join(dir, packedName), packed);
  fs.rmSync(path.join(dir, wasm));

  // The decoder's bytes as the characters U+0000 … U+00FF of a string: gzip packs that 1.1 KB
  // smaller than base64 (4.3 against 5.4 KB).
  const decoderText = JSON.stringify(buildDecoder().toString('latin1'));
  const decoder = await writeModule(dir, 'decoder', fill('decoder.js', "'__DECODER__'", decoderText));
  const unpacker = await writeModule(dir, 'unpack', fill('unpack.js', '__DECODER_MODULE__', decoder.name));

  // The app's JavaScript is preloaded by `preloadModules` once the shell is painted, not by
  // Trunk's links in <head>: on a slow link they would compete with that first paint.
  const preloads = [...index.matchAll(/<link crossorigin href=(\.\/[^ >]+\.js) integrity=(sha384-[^ >]+) rel=modulepreload>/g)];
  if (!preloads.length) throw new Error('post-build: index.html preloads no module');
  for (const [link] of preloads) index = replaceOnce(index, link, '', 'module preload');
  const modules = JSON.stringify(preloads.map(([, href, hash]) => [href, hash]));
  const packedIntegrity = integrity(packed);
  index = replaceOnce(
    index,
    `<link as=fetch crossorigin href=./${wasm} integrity=${integrity(bytes)} rel=preload type=application/wasm>`,
    // No preload of the packed wasm: `unpackedWasm` fetches it once the shell is painted.
    `<link crossorigin href=./${unpacker.name} integrity=${unpacker.integrity} rel=modulepreload>`,
    'wasm preload',
  );
  const glue = wasm.replace(/_bg\.wasm$/, '.js');
  index = replaceOnce(
    index,
    `import init, * as bindings from './${glue}';\nconst wasm = await init({ module_or_path: './${wasm}' });`,
    `import { preloadModules, shellPainted, unpackedWasm } from './${unpacker.name}';\n` +
      `const module_or_path = unpackedWasm('./${packedName}', ${split.length}, ${bytes.length}, '${packedIntegrity}');\n` +
      `await shellPainted();\npreloadModules(${modules});\n` +
      `const bindings = await import('./${glue}');\nconst wasm = await bindings.default({ module_or_path: await module_or_path });`,
    'wasm init',
  );
  fs.writeFileSync(indexPath, index);
  console.log(`post-build: ${wasm} ${bytes.length} → split ${split.length} → ${packedName} ${packed.length} bytes, unpacked by ${unpacker.name} with ${decoder.name}`);
}

/** The text of src/unpack/`file` with `placeholder` (there once) replaced by `value`. */
function fill(file, placeholder, value) {
  const source = fs.readFileSync(path.join(UNPACK, file), 'utf8');
  return replaceOnce(source, placeholder, value, `${placeholder} in src/unpack/${file}`);
}

/** Writes the module `code` minified into `dir` as `<stem>-<hash>.js`: its name and integrity. */
async function writeModule(dir, stem, code) {
  const text = await minified(code, true);
  const name = `${stem}-${crypto.createHash('sha256').update(text).digest('hex').slice(0, 16)}.js`;
  fs.writeFileSync(path.join(dir, name), text);
  return { name, integrity: integrity(Buffer.from(text, 'utf8')) };
}

/** Puts the page shell's script (tools/shell.mjs) first in index.html's body; minified in release builds. */
async function writeShell(dir, release) {
  const indexPath = path.join(dir, 'index.html');
  const script = shellScript(ROOT);
  const code = release ? await minified(script, false) : script;
  const index = replaceOnce(fs.readFileSync(indexPath, 'utf8'), '<body>', `<body><script>${code}</script>`, '<body>');
  fs.writeFileSync(indexPath, index);
  console.log(`post-build: page shell ${Buffer.byteLength(code)} bytes in index.html`);
}

/**
 * Moves the stylesheets into index.html (<style>, in their order) and drops their files: the
 * first paint waits for no request but the page's own (on a slow phone link a stylesheet costs a
 * round trip before anything shows; the three are 3.7 KB gzip).
 */
function inlineStyles(dir) {
  const indexPath = path.join(dir, 'index.html');
  let index = fs.readFileSync(indexPath, 'utf8');
  const links = [...index.matchAll(/<link\b[^>]*\brel="?stylesheet"?[^>]*>/g)].map(([link]) => [link, link.match(/\bhref="?\.\/([\w.-]+\.css)/)?.[1]]);
  if (!links.length || links.some(([, rel]) => !rel)) throw new Error('post-build: index.html links no stylesheet of its own');
  for (const [link, rel] of links) {
    const css = fs.readFileSync(path.join(dir, rel), 'utf8');
    if (css.includes('</style')) throw new Error(`post-build: ${rel} holds </style`);
    index = replaceOnce(index, link, `<style>${css}</style>`, `link to ${rel}`);
    fs.rmSync(path.join(dir, rel));
  }
  fs.writeFileSync(indexPath, index);
  console.log(`post-build: ${links.length} stylesheets inlined into index.html`);
}

const dir = process.argv[2] ?? process.env.TRUNK_STAGING_DIR;
if (!dir) {
  console.error('usage: node tools/post-build.mjs <dir>   (or run as a Trunk post_build hook)');
  process.exit(2);
}
const release = process.env.TRUNK_PROFILE === 'release';
await writeShell(dir, release);
inlineStyles(dir);
if (release) {
  dropUnusedExports(dir);
  shortenWasmImports(dir);
  await minifyScripts(dir);
  await packWasm(dir);
  const { scripts, styles } = writePolicy(dir);
  console.log(`post-build: Content-Security-Policy for ${scripts} inline scripts and ${styles} stylesheets`);
}
const { version, assets } = writeWorker(dir);
if (release) {
  const worker = path.join(dir, WORKER);
  fs.writeFileSync(worker, await minified(fs.readFileSync(worker, 'utf8'), false));
}
console.log(`post-build: ${WORKER} version ${version}, ${assets.length} files precached`);
