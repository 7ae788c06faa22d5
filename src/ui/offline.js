// Registers the service worker (sw.js, generated at build time by tools/sw-gen.mjs) beside
// index.html, whatever path the site is served from, and reports its state to the page:
// "ready" once the site is cached for offline use, "update" when a newer build is installed and
// waiting. takeUpdate() lets the waiting build take over and reloads the page into it.
let reloadOnSwitch = false;

export function watchOffline(onState) {
  const container = navigator.serviceWorker;
  if (!container) return;
  // A page that already ran under a worker reloads when another takes over (here or in another
  // tab), so it never runs the code of one build against the files of the next.
  const wasControlled = !!container.controller;
  container.addEventListener('controllerchange', () => {
    if (reloadOnSwitch || wasControlled) location.reload();
  });
  // The worker script is always checked against the server, never taken from the HTTP cache.
  container.register('./sw.js', { scope: './', updateViaCache: 'none' }).then(
    (registration) => {
      const report = () => {
        if (registration.waiting && container.controller) onState('update');
        else if (registration.active?.state === 'activated') onState('ready');
      };
      const follow = (worker) => worker?.addEventListener('statechange', report);
      follow(registration.installing);
      follow(registration.waiting);
      follow(registration.active);
      registration.addEventListener('updatefound', () => follow(registration.installing));
      report();
    },
    // A page opened from a file, or storage switched off: the app works, only not offline.
    (error) => console.warn('offline use unavailable:', error?.message ?? error),
  );
}

export function takeUpdate() {
  navigator.serviceWorker?.getRegistration('./').then((registration) => {
    if (!registration?.waiting) return;
    reloadOnSwitch = true;
    registration.waiting.postMessage('skip-waiting');
  });
}
