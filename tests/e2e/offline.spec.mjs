// Offline use: the service worker generated at build time (tools/sw-gen.mjs) precaches the site on
// the first visit; with the server stopped the page reloads and computes; a changed build is
// offered as an update and taken with one click, replacing the old cache (never a mix of builds).
// Each scenario gets a fresh browser context (its own service worker and caches); the static
// server is restarted on the same port (same origin) to go offline or to serve another build.
import { describe, test, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { harness, BASE_PATH, DIST, waitUntil, assertClose } from './harness.mjs';
import { startServer } from '../../tools/static-server.mjs';
import { writePolicy } from '../../tools/csp.mjs';
import { writeWorker } from '../../tools/sw-gen.mjs';

const h = harness();
const scratch = fs.mkdtempSync(path.join(os.tmpdir(), 'impacts-offline-'));
after(() => fs.rmSync(scratch, { recursive: true, force: true }));

/** Stops the static server; `root` given: serves that directory again on the same port. */
async function restartServer(root) {
  const port = h.server.port;
  await h.server.close();
  h.server = root ? await startServer({ root, base: BASE_PATH, port }) : { ...h.server, close: async () => {} };
}

/**
 * A second build as a release would make it: the JS glue under a new hashed name (index.html
 * refers to the new name), a marker in index.html, its Content-Security-Policy and sw.js
 * regenerated for these files.
 */
function changedBuild() {
  const dir = path.join(scratch, 'second');
  fs.rmSync(dir, { recursive: true, force: true });
  fs.cpSync(DIST, dir, { recursive: true });
  const js = fs.readdirSync(dir).find((f) => /^impacts-.*\.js$/.test(f));
  assert.ok(js, 'dist has the JS glue impacts-<hash>.js');
  const renamed = js.replace(/\.js$/, '-2.js');
  fs.renameSync(path.join(dir, js), path.join(dir, renamed));
  const index = fs.readFileSync(path.join(dir, 'index.html'), 'utf8');
  assert.ok(index.includes(js), 'index.html names the JS glue');
  assert.ok(index.includes('<title>'), 'index.html has a title');
  fs.writeFileSync(
    path.join(dir, 'index.html'),
    index.split(js).join(renamed).replace('<title>', '<meta name="impacts-build" content="second"><title>'),
  );
  // The inline script names the JS glue: its hash in the policy changes as a release writes it.
  writePolicy(dir);
  const { version } = writeWorker(dir);
  return { dir, version, renamed };
}

/** The service worker’s caches (beside them the page keeps its unpacked wasm, src/unpack/unpack.js). */
const cacheNames = () => h.page.evaluate(async () => (await caches.keys()).filter((k) => k !== 'impacts unpacked wasm'));
const buildMarker = () =>
  h.page.evaluate(() => document.querySelector('meta[name="impacts-build"]')?.content ?? 'first');

async function firstVisit(query) {
  await h.open(query);
  await h.page.waitForSelector('[data-offline="ready"]', { timeout: 15000 });
  assert.match(await h.page.locator('[data-offline]').innerText(), /offline/i, 'the page says it is ready for offline use');
  const names = await cacheNames();
  assert.equal(names.length, 1, `one cache after the first visit: ${JSON.stringify(names)}`);
}

describe('offline after the first visit', () => {
  test('server stopped: the page reloads and two calculators compute', async () => {
    await firstVisit('c=restitution&h0=1&hf=0.25');
    await restartServer(null);
    try {
      await h.reload();
      assertClose(await h.waitSi('e'), 0.5, 1e-9, 'restitution e offline');
      await h.setInput('hf', '0.36');
      await waitUntil(() => h.readSi('e'), (e) => Math.abs(e - 0.6) < 1e-9, { message: 'e = 0.6 after editing offline' });

      await h.page.goto(h.url('c=collision&m1=1&m2=1&v10=1&v20=0&e=1'), { waitUntil: 'load' });
      await h.waitForRoot();
      assertClose(await h.waitSi('v2f'), 1, 1e-9, 'collision v2f offline');
      await h.setInput('e', '0');
      await waitUntil(() => h.readSi('v2f'), (v) => Math.abs(v - 0.5) < 1e-9, { message: 'v2f = 0.5, plastic, offline' });
      assert.deepEqual(await h.findNaN(), []);
    } finally {
      await restartServer(DIST);
    }
  });

  test('a changed build is offered as an update and taken with one click', async () => {
    const second = changedBuild();
    await firstVisit('c=restitution&h0=1&hf=0.25');
    const [oldCache] = await cacheNames();
    assert.ok(!oldCache.endsWith(second.version), 'the first build has another cache version');
    await restartServer(second.dir);
    try {
      await h.reload();
      await h.page.waitForSelector('[data-offline="update"]', { timeout: 15000 });
      // Until the reader takes it, the page stays wholly on the first build.
      assert.equal(await buildMarker(), 'first', 'the waiting build does not leak into the open page');
      assertClose(await h.waitSi('e'), 0.5, 1e-9, 'restitution e before the update');
      assert.ok(!h.requests.some((u) => u.endsWith(second.renamed)), 'the new JS is not loaded into the old page');

      await Promise.all([
        h.page.waitForEvent('load'),
        h.page.locator('[data-update]').click(),
      ]);
      await h.waitForRoot();
      assert.equal(await buildMarker(), 'second', 'the page reloaded into the second build');
      assert.ok(h.requests.some((u) => u.endsWith(second.renamed)), 'the second build’s JS is running');
      assertClose(await h.waitSi('e'), 0.5, 1e-9, 'restitution e after the update, state kept');
      await h.page.waitForSelector('[data-offline="ready"]', { timeout: 15000 });
      const names = await waitUntil(cacheNames, (n) => n.length === 1, { message: 'only the new cache is left' });
      assert.ok(names[0].endsWith(second.version), `the cache left is the second build’s: ${names[0]}`);
    } finally {
      await restartServer(DIST);
    }
  });
});
