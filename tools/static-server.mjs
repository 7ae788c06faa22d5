// Tiny dependency-free static file server for the built site (dist/), mounted under a sub-path
// (default /course/impacts/) to prove the site works from any path. Binds 127.0.0.1 only.
// With `gzip` (--gzip) it compresses as a static host does: text files (html, js, css, json,
// txt, svg …) are sent gzip-encoded to a client that accepts it, everything else (the packed
// wasm, images) as it is.
//
//   node tools/static-server.mjs [--root dist] [--base /course/impacts/] [--port 0] [--gzip]
//   import { startServer } from './static-server.mjs'; const s = await startServer({ root, base });
//   s.url -> 'http://127.0.0.1:<port>/course/impacts/'; await s.close();
import http from 'node:http';
import fs from 'node:fs';
import fsp from 'node:fs/promises';
import path from 'node:path';
import zlib from 'node:zlib';
import { fileURLToPath } from 'node:url';

export const DEFAULT_BASE = '/course/impacts/';

const MIME = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.wasm': 'application/wasm',
  '.json': 'application/json; charset=utf-8',
  '.webmanifest': 'application/manifest+json; charset=utf-8',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.jpg': 'image/jpeg',
  '.jpeg': 'image/jpeg',
  '.gif': 'image/gif',
  '.webp': 'image/webp',
  '.ico': 'image/x-icon',
  '.woff': 'font/woff',
  '.woff2': 'font/woff2',
  '.ttf': 'font/ttf',
  '.txt': 'text/plain; charset=utf-8',
  '.map': 'application/json; charset=utf-8',
  '.xml': 'application/xml; charset=utf-8',
};

/** Content types a static host compresses (text); the rest is sent as it is. */
const COMPRESSIBLE = /^(text\/|application\/(json|javascript|manifest\+json|xml)|image\/svg\+xml)/;

export function mimeType(file) {
  return MIME[path.extname(file).toLowerCase()] ?? 'application/octet-stream';
}

function normaliseBase(base) {
  let b = base || '/';
  if (!b.startsWith('/')) b = '/' + b;
  if (!b.endsWith('/')) b += '/';
  return b;
}

/**
 * Start serving `root` under `base` on 127.0.0.1:`port` (0 = a free port).
 * Resolves to { url, origin, base, port, root, close(), requests } where `requests` logs
 * "<status> <METHOD> <path>" for every request (useful in test diagnostics).
 */
export async function startServer({ root = 'dist', base = DEFAULT_BASE, port = 0, host = '127.0.0.1', log = false, gzip = false } = {}) {
  const rootDir = path.resolve(root);
  const mount = normaliseBase(base);
  const st = await fsp.stat(rootDir).catch(() => null);
  if (!st?.isDirectory()) throw new Error(`static-server: root directory ${rootDir} does not exist (build first)`);
  const requests = [];
  // Compressed once per file and version (gzip -9, as a host that precompresses would).
  const gzipped = new Map();
  const gzipOf = async (file, fst) => {
    const key = `${file}\0${fst.mtimeMs}\0${fst.size}`;
    if (!gzipped.has(key)) gzipped.set(key, zlib.gzipSync(await fsp.readFile(file), { level: 9 }));
    return gzipped.get(key);
  };

  const server = http.createServer(async (req, res) => {
    const done = (status, headers = {}, body = '') => {
      requests.push(`${status} ${req.method} ${req.url}`);
      if (log) console.log(`${status} ${req.method} ${req.url}`);
      res.writeHead(status, { 'cache-control': 'no-cache', 'x-content-type-options': 'nosniff', ...headers });
      res.end(req.method === 'HEAD' ? undefined : body);
    };
    try {
      if (req.method !== 'GET' && req.method !== 'HEAD') return done(405, { allow: 'GET, HEAD' }, 'method not allowed');
      const url = new URL(req.url, 'http://localhost');
      let pathname;
      try { pathname = decodeURIComponent(url.pathname); } catch { return done(400, {}, 'bad request'); }
      if (pathname.includes('\0')) return done(400, {}, 'bad request');
      if (pathname + '/' === mount) return done(301, { location: mount + url.search });
      if (!pathname.startsWith(mount)) return done(404, { 'content-type': 'text/plain; charset=utf-8' }, `not found (the site is under ${mount})`);
      const rel = pathname.slice(mount.length);
      let file = path.resolve(rootDir, '.' + path.posix.normalize('/' + rel));
      if (file !== rootDir && !file.startsWith(rootDir + path.sep)) return done(403, {}, 'forbidden');
      let fst = await fsp.stat(file).catch(() => null);
      if (fst?.isDirectory()) {
        if (!pathname.endsWith('/')) return done(301, { location: pathname + '/' + url.search });
        file = path.join(file, 'index.html');
        fst = await fsp.stat(file).catch(() => null);
      }
      if (!fst?.isFile()) return done(404, { 'content-type': 'text/plain; charset=utf-8' }, 'not found');
      const type = mimeType(file);
      const headers = { 'content-type': type, 'content-length': fst.size };
      requests.push(`200 ${req.method} ${req.url}`);
      if (log) console.log(`200 ${req.method} ${req.url}`);
      if (gzip && COMPRESSIBLE.test(type)) {
        headers.vary = 'accept-encoding';
        if (/\bgzip\b/.test(req.headers['accept-encoding'] ?? '')) {
          const body = await gzipOf(file, fst);
          res.writeHead(200, { 'cache-control': 'no-cache', 'x-content-type-options': 'nosniff', ...headers, 'content-encoding': 'gzip', 'content-length': body.length });
          return res.end(req.method === 'HEAD' ? undefined : body);
        }
      }
      res.writeHead(200, { 'cache-control': 'no-cache', 'x-content-type-options': 'nosniff', ...headers });
      if (req.method === 'HEAD') return res.end();
      fs.createReadStream(file).on('error', () => res.destroy()).pipe(res);
    } catch (err) {
      done(500, {}, 'internal error');
      if (log) console.error(err);
    }
  });

  await new Promise((resolve, reject) => {
    server.once('error', reject);
    server.listen(port, host, resolve);
  });
  const actualPort = server.address().port;
  const origin = `http://${host}:${actualPort}`;
  return {
    origin,
    url: origin + mount,
    base: mount,
    port: actualPort,
    root: rootDir,
    requests,
    close: () => new Promise((resolve) => {
      server.close(() => resolve());
      server.closeAllConnections?.();
    }),
  };
}

// CLI
if (process.argv[1] && path.resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  const args = process.argv.slice(2);
  const opt = (name, dflt) => {
    const i = args.indexOf(`--${name}`);
    return i >= 0 && i + 1 < args.length ? args[i + 1] : dflt;
  };
  const here = path.dirname(fileURLToPath(import.meta.url));
  const s = await startServer({
    root: opt('root', path.join(here, '..', 'dist')),
    base: opt('base', DEFAULT_BASE),
    port: Number(opt('port', process.env.PORT ?? 0)),
    log: args.includes('--log'),
    gzip: args.includes('--gzip'),
  });
  console.log(`serving ${s.root} at ${s.url}  (Ctrl-C to stop)`);
  const stop = async () => { await s.close(); process.exit(0); };
  process.on('SIGINT', stop);
  process.on('SIGTERM', stop);
}
