// The LZMA unpacker of the release build (src/unpack: lib.rs compiled into decoder.js by
// tools/post-build.mjs), run in node on the built module of dist/: every stream `xz` writes with
// the settings it offers decodes to the bytes it packed, a broken stream fails with a message,
// and the app's packed wasm in dist/ unpacks and joins (code_streams.rs) to the module index.html
// expects.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import crypto from 'node:crypto';
import fs from 'node:fs';
import path from 'node:path';
import { DIST } from './harness.mjs';

const decoder = fs.readdirSync(DIST).find((f) => /^decoder-[0-9a-f]+\.js$/.test(f));
const { unlzma, unpackWasm } = await import(path.join(DIST, decoder));

const xz = (bytes, options) => execFileSync('xz', ['--format=lzma', ...options, '--stdout'], { input: bytes, maxBuffer: 1 << 26 });

/** Bytes from a seeded generator: the same on every run. */
function noise(length, seed) {
  const out = Buffer.alloc(length);
  let x = seed;
  for (let i = 0; i < length; i++) {
    x = (Math.imul(x, 1103515245) + 12345) >>> 0;
    out[i] = x >>> 24;
  }
  return out;
}

const english = fs.readFileSync(new URL('../../src/i18n/en.txt', import.meta.url));
const inputs = {
  empty: Buffer.alloc(0),
  'one byte': Buffer.from([0x2a]),
  noise: noise(200_000, 7),
  // Long and overlapping matches (a distance shorter than the length), and repeats of old distances.
  runs: Buffer.concat(Array.from({ length: 400 }, (_, i) => Buffer.alloc(1 + (i % 37) * 11, i % 3 ? 'ab' : 'abcabd'))),
  text: english,
  'text and noise': Buffer.concat([english.subarray(0, 50_000), noise(30_000, 3), english.subarray(0, 50_000)]),
};

describe('unpacking what xz packed', () => {
  const settings = [
    ['-0'],
    ['-6'],
    ['-9e'],
    ['--lzma1=preset=6,lc=0,lp=0,pb=0'],
    ['--lzma1=preset=6,lc=4,lp=0,pb=4'],
    ['--lzma1=preset=6,lc=1,lp=3,pb=1'],
    ['--lzma1=preset=6,lc=0,lp=4,pb=2'],
  ];
  for (const [name, bytes] of Object.entries(inputs)) {
    test(`${name} (${bytes.length} bytes), with each setting`, async () => {
      for (const options of settings) {
        const out = await unlzma(xz(bytes, options), bytes.length);
        assert.ok(Buffer.from(out).equals(bytes), `${name}, xz ${options.join(' ')}: the bytes unpacked differ`);
      }
    });
  }
});

describe('a broken stream fails with a message', () => {
  const packed = xz(inputs.text, ['-6']);
  const size = inputs.text.length;
  test('cut short', async () => {
    await assert.rejects(unlzma(packed.subarray(0, packed.length >> 1), size), /unlzma: the stream is cut short/);
    await assert.rejects(unlzma(packed.subarray(0, 10), size), /unlzma: the stream is cut short/);
  });
  test('a size larger than the stream holds', async () => {
    await assert.rejects(unlzma(packed, size + 1), /unlzma: the stream ended early/);
  });
  test('properties out of range', async () => {
    for (const props of [225, 9 * 4 + 1]) {
      const bad = Buffer.from(packed);
      bad[0] = props;
      await assert.rejects(unlzma(bad, size), /unlzma: bad properties byte/);
    }
  });
  test('a header that records another size', async () => {
    const bad = Buffer.from(packed);
    bad.writeBigUInt64LE(BigInt(size - 1), 5);
    await assert.rejects(unlzma(bad, size), /unlzma: the header records another size/);
  });
});

test('the packed wasm of dist/ unpacks to the module index.html expects', async () => {
  const index = fs.readFileSync(path.join(DIST, 'index.html'), 'utf8');
  const call = index.match(/unpackedWasm\('\.\/([^']+\.wasm\.lzma)', (\d+), (\d+), '(sha384-[^']+)'\)/);
  assert.ok(call, 'index.html asks unpackedWasm for the packed wasm');
  const [, name, size, wasmSize, integrity] = call;
  assert.ok(!fs.readdirSync(DIST).some((f) => f.endsWith('.wasm')), 'no unpacked .wasm is shipped');
  const packed = fs.readFileSync(path.join(DIST, name));
  assert.equal(`sha384-${crypto.createHash('sha384').update(packed).digest('base64')}`, integrity, 'the integrity is the packed file’s');
  // Not preloaded: unpackedWasm fetches it once the page shell is painted.
  assert.ok(!index.includes(`href=./${name}`), 'no preload of the packed wasm');
  const wasm = await unpackWasm(packed, Number(size), Number(wasmSize));
  assert.equal(wasm.length, Number(wasmSize));
  assert.ok(WebAssembly.validate(wasm), 'a valid wasm module');
  assert.ok(packed.length < 0.8 * zlibSize(wasm), `packed 20 % smaller than gzip at least: ${packed.length} against ${zlibSize(wasm)}`);
  // Split, the code packs smaller than the module LZMA-packed as it is.
  const whole = xz(Buffer.from(wasm), ['--lzma1=preset=9e,lc=4,lp=0,pb=0']).length;
  assert.ok(packed.length < 0.97 * whole, `the split form packs 3 % smaller at least: ${packed.length} against ${whole}`);
  // wasm-streams' exports, and their classes in the glue, are dropped (tools/drop-exports.mjs).
  const exported = WebAssembly.Module.exports(new WebAssembly.Module(wasm)).map((e) => e.name);
  assert.deepEqual(exported.filter((name) => /intounderlying/i.test(name)), [], 'no export of wasm-streams');
  const glue = fs.readdirSync(DIST).find((f) => /^impacts-[0-9a-f]+\.js$/.test(f));
  assert.doesNotMatch(fs.readFileSync(path.join(DIST, glue), 'utf8'), /IntoUnderlying/, 'no wasm-streams class in the glue');
  assert.ok(exported.includes('__wbindgen_start'), `the glue's own exports stay: ${exported.slice(0, 8)}`);
});

describe('a packed wasm that does not join fails with a message', () => {
  const index = fs.readFileSync(path.join(DIST, 'index.html'), 'utf8');
  const [, name, size, wasmSize] = index.match(/unpackedWasm\('\.\/([^']+)', (\d+), (\d+),/);
  const packed = fs.readFileSync(path.join(DIST, name));
  test('a module size other than the one split', async () => {
    await assert.rejects(unpackWasm(packed, Number(size), Number(wasmSize) + 1), /unlzma: the streams do not join/);
    await assert.rejects(unpackWasm(packed, Number(size), Number(wasmSize) - 1), /unlzma: the streams do not join/);
  });
  test('bytes that are no split form', async () => {
    const text = xz(english, ['-6']);
    await assert.rejects(unpackWasm(text, english.length, english.length), /unlzma: the streams do not join/);
  });
});

function zlibSize(bytes) {
  return execFileSync('gzip', ['-9c'], { input: bytes, maxBuffer: 1 << 26 }).length;
}
