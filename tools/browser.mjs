// Launch Debian's chromium through playwright-core (never a downloaded browser: `npx playwright
// install` cannot work here). Shared by tests/e2e/harness.mjs and tools/bench.mjs.
import { chromium } from 'playwright-core';

export const CHROMIUM = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';

// --no-sandbox: we run as root; the rest keeps chromium from phoning home (no network here).
export const CHROMIUM_ARGS = [
  '--no-sandbox',
  '--disable-gpu',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--disable-default-apps',
  '--disable-extensions',
];

export function launchBrowser(extra = {}) {
  return chromium.launch({
    executablePath: CHROMIUM,
    headless: process.env.E2E_HEADED !== '1',
    args: CHROMIUM_ARGS,
    ...extra,
  });
}
