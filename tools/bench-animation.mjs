// Frames of the bar-impact animation (run after `trunk build --release`):
//   node tools/bench-animation.mjs [--seconds 5] [--dist dist]
// Opens bar-impact with a window of 40 round trips, presses Play and, for the given time,
// records every requestAnimationFrame tick and every redraw of the three plots in the page.
// A frame counts as dropped when the gap between two ticks exceeds 1.5 display periods
// (the period is the median gap), or when a tick passes without the profile being redrawn.
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { startServer } from './static-server.mjs';
import { launchBrowser } from './browser.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const args = process.argv.slice(2);
const opt = (name, dflt) => {
  const i = args.indexOf(`--${name}`);
  return i >= 0 && i + 1 < args.length ? args[i + 1] : dflt;
};
const DIST = path.resolve(opt('dist', path.join(here, '..', 'dist')));
const SECONDS = Number(opt('seconds', 5));

const server = await startServer({ root: DIST, base: '/course/impacts/' });
const browser = await launchBrowser();
try {
  const context = await browser.newContext({ viewport: { width: 1280, height: 900 } });
  const page = await context.newPage();
  await page.goto(`${server.url}?c=bar-impact&window=40&t=0`);
  await page.waitForSelector('button[data-play="profile"]', { timeout: 15000 });
  const r = await page.evaluate(async (seconds) => {
    const profile = document.querySelector('canvas[data-plot="profile"]');
    const drawn = () => Number(profile.dataset.drawn ?? 0);
    const ticks = [];
    const draws = [];
    let running = true;
    const tick = (t) => {
      ticks.push(t);
      draws.push(drawn());
      if (running) requestAnimationFrame(tick);
    };
    document.querySelector('button[data-play="profile"]').click();
    requestAnimationFrame(tick);
    await new Promise((res) => setTimeout(res, seconds * 1000));
    running = false;
    document.querySelector('button[data-play="profile"]').click();
    return { ticks, draws };
  }, SECONDS);
  const gaps = r.ticks.slice(1).map((t, i) => t - r.ticks[i]);
  const sorted = [...gaps].sort((a, b) => a - b);
  const period = sorted[Math.floor(sorted.length / 2)];
  const late = gaps.filter((g) => g > 1.5 * period).reduce((n, g) => n + Math.round(g / period) - 1, 0);
  const stale = r.draws.slice(1).filter((d, i) => d === r.draws[i]).length;
  const redraws = r.draws[r.draws.length - 1] - r.draws[0];
  console.log(
    `bar-impact animation, ${SECONDS} s, window 40 round trips: ${r.ticks.length} frames, period ${period.toFixed(2)} ms, ` +
      `dropped ${late} (late ticks), ${stale} ticks without a new profile, ${redraws} profile redraws`,
  );
  await context.close();
} finally {
  await browser.close();
  await server.close();
}
