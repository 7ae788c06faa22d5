// Startup benchmark: Lighthouse's default mobile profile (simulated slow 4G, 4× slower CPU, a
// phone's screen) on the pages of issue #30, against the release build served as a static host
// serves it (tools/static-server.mjs with gzip: text files gzip-encoded, the packed wasm as it is),
// under the sub-path /course/impacts/.
//
//   node tools/bench-startup.mjs [--runs 3] [--dist dist [--dist other-dist …]] [--page '<query>' …]
//                                [--lighthouse <dir>] [--json <dir>] [--verbose]
//
// Lighthouse 12.2.3 (newer releases need Node 22) is not a dependency of the project (110 MB):
// install it once beside the project and point at it, e.g.
//   npm install --prefix /tmp/lh lighthouse@12.2.3 && node tools/bench-startup.mjs --lighthouse /tmp/lh
// (or $LIGHTHOUSE_DIR; without either it is looked for in the project's node_modules). Chromium is
// Debian's ($CHROME_PATH, default /usr/bin/chromium), run with --no-sandbox --headless=new
// --disable-gpu, a fresh browser for every run.
//
// Several --dist directories are measured in alternating runs (page by page, build by build), the
// only comparison that holds on a shared machine whose speed changes from minute to minute. Each
// figure is the median of --runs; the runs and the load average at each run are printed beside it.
// --json keeps every report (<dir>/<build>-<page>-<run>.json) for a closer look.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { startServer } from './static-server.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const args = process.argv.slice(2);
const opt = (name, dflt) => {
  const i = args.indexOf(`--${name}`);
  return i >= 0 && i + 1 < args.length ? args[i + 1] : dflt;
};
const opts = (name) => args.flatMap((a, i) => (a === `--${name}` && i + 1 < args.length ? [args[i + 1]] : []));

const RUNS = Number(opt('runs', 3));
const DISTS = (opts('dist').length ? opts('dist') : [path.join(here, '..', 'dist')]).map((d) => path.resolve(d));
const PAGES = opts('page').length ? opts('page') : ['', 'c=stopping', 'c=forced-vibration', 'c=bar-impact', 'c=spring-impact&embed=1'];
const JSON_DIR = opt('json', null);
const VERBOSE = args.includes('--verbose');
const CHROME = process.env.CHROME_PATH ?? '/usr/bin/chromium';
const CHROME_FLAGS = ['--no-sandbox', '--headless=new', '--disable-gpu'];
// The goal of issue #30.
const GOAL = { score: 0.98, fcp: 1200, lcp: 2000, tbt: 50, cls: 0.02 };

/** Lighthouse and chrome-launcher from --lighthouse, $LIGHTHOUSE_DIR or the project. */
async function loadLighthouse() {
  const dirs = [opt('lighthouse', null), process.env.LIGHTHOUSE_DIR, path.join(here, '..')].filter(Boolean);
  for (const dir of dirs) {
    const modules = path.join(path.resolve(dir), 'node_modules');
    const lhMain = path.join(modules, 'lighthouse', 'core', 'index.js');
    if (!fs.existsSync(lhMain)) continue;
    const version = JSON.parse(fs.readFileSync(path.join(modules, 'lighthouse', 'package.json'), 'utf8')).version;
    const launcherPkg = JSON.parse(fs.readFileSync(path.join(modules, 'chrome-launcher', 'package.json'), 'utf8'));
    const launcherMain = path.join(modules, 'chrome-launcher', launcherPkg.exports?.['.']?.import ?? launcherPkg.main ?? 'dist/index.js');
    const { default: lighthouse } = await import(pathToFileURL(lhMain).href);
    const launcher = await import(pathToFileURL(launcherMain).href);
    return { lighthouse, launch: launcher.launch ?? launcher.default.launch, version };
  }
  console.error('bench-startup: no Lighthouse found: `npm install --prefix /tmp/lh lighthouse@12.2.3`, then --lighthouse /tmp/lh');
  process.exit(2);
}

const median = (xs) => {
  const t = xs.filter((x) => Number.isFinite(x)).sort((a, b) => a - b);
  if (!t.length) return NaN;
  return t.length % 2 ? t[(t.length - 1) / 2] : (t[t.length / 2 - 1] + t[t.length / 2]) / 2;
};
const loadavg = () => os.loadavg()[0].toFixed(1);
const pad = (s, n) => String(s).padEnd(n);
const lpad = (s, n) => String(s).padStart(n);

const { lighthouse, launch, version } = await loadLighthouse();
for (const dist of DISTS) {
  if (!fs.existsSync(path.join(dist, 'index.html'))) {
    console.error(`bench-startup: ${dist}/index.html missing: run \`trunk build --release --offline\` first`);
    process.exit(2);
  }
}
const servers = await Promise.all(DISTS.map((root) => startServer({ root, base: '/course/impacts/', gzip: true })));
const names = DISTS.map((d, i) => (DISTS.length > 1 ? `${i + 1}:${path.basename(d)}` : path.basename(d)));
if (JSON_DIR) fs.mkdirSync(JSON_DIR, { recursive: true });

/** One Lighthouse run of `url` in a fresh Chromium: the figures of the report. */
async function runOnce(url, jsonName) {
  const chrome = await launch({ chromePath: CHROME, chromeFlags: CHROME_FLAGS });
  try {
    const result = await lighthouse(url, { port: chrome.port, output: 'json', logLevel: 'error', onlyCategories: ['performance'] });
    const lhr = result.lhr;
    if (JSON_DIR) fs.writeFileSync(path.join(JSON_DIR, `${jsonName}.json`), result.report);
    const a = lhr.audits;
    const value = (id) => a[id]?.numericValue ?? NaN;
    const observed = a.metrics?.details?.items?.[0] ?? {};
    const lcpElement = a['largest-contentful-paint-element']?.details?.items?.[0]?.items?.[0]?.node?.snippet ?? '';
    const longTasks = (a['long-tasks']?.details?.items ?? []).map((t) => `${Math.round(t.duration)}@${Math.round(t.startTime)} ${String(t.url).split('/').pop()}`);
    return {
      score: lhr.categories.performance.score ?? NaN,
      fcp: value('first-contentful-paint'),
      lcp: value('largest-contentful-paint'),
      tbt: value('total-blocking-time'),
      cls: value('cumulative-layout-shift'),
      si: value('speed-index'),
      tti: value('interactive'),
      bytes: value('total-byte-weight'),
      observed: { fcp: observed.observedFirstContentfulPaint, lcp: observed.observedLargestContentfulPaint, load: observed.observedLoad },
      lcpElement,
      longTasks,
      warnings: lhr.runWarnings ?? [],
      error: lhr.runtimeError?.message,
    };
  } finally {
    await chrome.kill();
  }
}

console.log(`Startup: Lighthouse ${version}, default mobile profile (simulated slow 4G, 4× CPU), ${CHROME}`);
console.log(`  served by tools/static-server.mjs --gzip under /course/impacts/; ${RUNS} runs per page and build, alternating; ${os.cpus().length} cores`);
const results = new Map(); // `${build}\0${page}` -> [run …]
try {
  for (let run = 0; run < RUNS; run++) {
    for (const page of PAGES) {
      for (let b = 0; b < DISTS.length; b++) {
        const url = servers[b].url + (page ? `?${page}` : '');
        const load = loadavg();
        const r = await runOnce(url, `${b + 1}-${page.replace(/[^\w-]+/g, '_') || 'index'}-${run + 1}`);
        r.load = load;
        const key = `${b}\0${page}`;
        if (!results.has(key)) results.set(key, []);
        results.get(key).push(r);
        const tag = `${pad(names[b], 20)} ${pad(page || '(index)', 26)} run ${run + 1}`;
        if (r.error) console.log(`  ${tag}: ERROR ${r.error}`);
        else
          console.log(
            `  ${tag}: score ${r.score.toFixed(2)}  FCP ${r.fcp.toFixed(0)}  LCP ${r.lcp.toFixed(0)}  TBT ${r.tbt.toFixed(0)}  CLS ${r.cls.toFixed(3)}  ` +
              `SI ${r.si.toFixed(0)}  ${(r.bytes / 1024).toFixed(1)} KB  (load ${load}; observed FCP ${r.observed.fcp} LCP ${r.observed.lcp})`,
          );
        if (VERBOSE) {
          console.log(`      LCP element: ${r.lcpElement}`);
          if (r.longTasks.length) console.log(`      long tasks (simulated ms @ start): ${r.longTasks.slice(0, 8).join(', ')}`);
          for (const w of r.warnings) console.log(`      warning: ${w}`);
        }
      }
    }
  }
} finally {
  await Promise.all(servers.map((s) => s.close()));
}

const mark = (ok) => (ok ? ' ' : '!');
for (let b = 0; b < DISTS.length; b++) {
  console.log(`\n${names[b]} (${DISTS[b]}): medians of ${RUNS} runs; ! = misses the goal (score ≥ ${GOAL.score}, FCP ≤ ${GOAL.fcp} ms, LCP ≤ ${GOAL.lcp} ms, TBT ≤ ${GOAL.tbt} ms, CLS ≤ ${GOAL.cls})`);
  console.log(`  | ${pad('page', 26)} | ${lpad('score', 6)} | ${lpad('FCP', 8)} | ${lpad('LCP', 8)} | ${lpad('TBT', 7)} | ${lpad('CLS', 7)} | ${lpad('SI', 8)} | ${lpad('transfer', 9)} | runs (score) | load |`);
  console.log(`  |${'-'.repeat(28)}|${'-'.repeat(8)}|${'-'.repeat(10)}|${'-'.repeat(10)}|${'-'.repeat(9)}|${'-'.repeat(9)}|${'-'.repeat(10)}|${'-'.repeat(11)}|--------------|------|`);
  for (const page of PAGES) {
    const rs = (results.get(`${b}\0${page}`) ?? []).filter((r) => !r.error);
    if (!rs.length) continue;
    const m = (k) => median(rs.map((r) => r[k]));
    const [score, fcp, lcp, tbt, cls, si, bytes] = ['score', 'fcp', 'lcp', 'tbt', 'cls', 'si', 'bytes'].map(m);
    console.log(
      `  | ${pad(page ? `?${page}` : 'index', 26)} | ${lpad(score.toFixed(2), 5)}${mark(score >= GOAL.score)}| ${lpad((fcp / 1000).toFixed(2) + ' s', 7)}${mark(fcp <= GOAL.fcp)}| ` +
        `${lpad((lcp / 1000).toFixed(2) + ' s', 7)}${mark(lcp <= GOAL.lcp)}| ${lpad(tbt.toFixed(0) + ' ms', 6)}${mark(tbt <= GOAL.tbt)}| ${lpad(cls.toFixed(3), 6)}${mark(cls <= GOAL.cls)}| ` +
        `${lpad((si / 1000).toFixed(2) + ' s', 8)} | ${lpad((bytes / 1024).toFixed(1) + ' KB', 9)} | ${pad(rs.map((r) => r.score.toFixed(2)).join(' '), 12)} | ${rs.map((r) => r.load).join(' ')} |`,
    );
  }
}
console.log(`\nload average after: ${os.loadavg().map((l) => l.toFixed(2)).join(' ')}`);
