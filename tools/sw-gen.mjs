// Writes the service worker `sw.js` into a built site (from tools/post-build.mjs, Trunk's
// post-build hook), from tools/sw.template.js with the exact list of the site's files and a cache
// version derived from their contents: any change of the build gives a new worker, a new cache
// and a clean switch.
import crypto from 'node:crypto';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
export const WORKER = 'sw.js';

/** Every file under `dir` (posix paths relative to it), sorted, without the worker itself. */
export function siteFiles(dir) {
  const out = [];
  const walk = (sub) => {
    for (const entry of fs.readdirSync(path.join(dir, sub), { withFileTypes: true })) {
      const rel = sub ? `${sub}/${entry.name}` : entry.name;
      if (entry.isDirectory()) walk(rel);
      else if (entry.isFile() && rel !== WORKER) out.push(rel);
    }
  };
  walk('');
  return out.sort();
}

/** Writes `<dir>/sw.js`; returns { version, assets }. */
export function writeWorker(dir) {
  const assets = siteFiles(dir);
  if (!assets.includes('index.html')) throw new Error(`sw-gen: no index.html in ${dir}`);
  const hash = crypto.createHash('sha256');
  for (const rel of assets) {
    hash.update(rel + '\0');
    hash.update(fs.readFileSync(path.join(dir, rel)));
  }
  const version = hash.digest('hex').slice(0, 16);
  const template = fs.readFileSync(path.join(here, 'sw.template.js'), 'utf8');
  const worker = template
    .replace('"__VERSION__"', JSON.stringify(version))
    .replace('["__ASSETS__"]', JSON.stringify(assets.map((a) => './' + a)));
  fs.writeFileSync(path.join(dir, WORKER), worker);
  return { version, assets };
}

