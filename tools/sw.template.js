// Service worker of "Impacts and vibrations", written into the built site by tools/sw-gen.mjs:
// VERSION and ASSETS are filled in there. It precaches the whole site on install and then serves
// it from that one cache, so a page never mixes the JS of one build with the wasm of another.
// A new build installs beside the old one and waits until the page asks it to take over
// (src/ui/offline.js); on activation it deletes the caches of older builds of the same scope.
const VERSION = "__VERSION__";
const ASSETS = ["__ASSETS__"];
// Caches are per origin: the scope in the name keeps copies of the site at other paths apart.
const PREFIX = `impacts ${self.registration.scope} `;
const CACHE = PREFIX + VERSION;
const INDEX = new URL('./index.html', self.registration.scope).href;
// The app's own page, under any query string; other pages beside it are none of its business.
const APP_PATHS = [new URL(self.registration.scope).pathname, new URL(INDEX).pathname];

self.addEventListener('install', (event) => {
  event.waitUntil(
    caches.open(CACHE).then((cache) => cache.addAll(ASSETS.map((a) => new Request(a, { cache: 'reload' })))),
  );
});

self.addEventListener('activate', (event) => {
  event.waitUntil(
    caches
      .keys()
      .then((keys) => Promise.all(keys.filter((k) => k.startsWith(PREFIX) && k !== CACHE).map((k) => caches.delete(k))))
      .then(() => self.clients.claim()),
  );
});

self.addEventListener('message', (event) => {
  if (event.data === 'skip-waiting') self.skipWaiting();
});

self.addEventListener('fetch', (event) => {
  const request = event.request;
  if (request.method !== 'GET' || !request.url.startsWith(self.registration.scope)) return;
  const isApp = request.mode === 'navigate' && APP_PATHS.includes(new URL(request.url).pathname);
  const key = isApp ? INDEX : request;
  event.respondWith(
    caches
      .open(CACHE)
      .then((cache) => cache.match(key))
      .then((hit) => hit ?? fetch(request)),
  );
});
