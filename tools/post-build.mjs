// Trunk's post-build hook (see Trunk.toml), on the staging dist:
//  1. in release builds, minifies the JavaScript with terser and writes the new integrity
//     hashes into index.html (Trunk 0.21's own minifier gives up on wasm-bindgen's module and
//     ships it as it is: 9.7 KB gzip instead of 7.4);
//  2. writes the service worker (tools/sw-gen.mjs), last, so that it lists the final files, and
//     in release builds minifies it too.
//
//   node tools/post-build.mjs [dir]   dir defaults to $TRUNK_STAGING_DIR; minifies when
//                                     $TRUNK_PROFILE is "release"
import crypto from 'node:crypto';
import fs from 'node:fs';
import path from 'node:path';
import { minify } from 'terser';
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

const dir = process.argv[2] ?? process.env.TRUNK_STAGING_DIR;
if (!dir) {
  console.error('usage: node tools/post-build.mjs <dir>   (or run as a Trunk post_build hook)');
  process.exit(2);
}
const release = process.env.TRUNK_PROFILE === 'release';
if (release) await minifyScripts(dir);
const { version, assets } = writeWorker(dir);
if (release) {
  const worker = path.join(dir, WORKER);
  fs.writeFileSync(worker, await minified(fs.readFileSync(worker, 'utf8'), false));
}
console.log(`post-build: ${WORKER} version ${version}, ${assets.length} files precached`);
