// The page shell painted before the wasm runs (issue #30): a classic inline script at the start of
// index.html's <body> that writes, for the URL it is opened with, the markup the app renders first
// (the site header and, for `?c=<id>`, the calculator's crumbs, title and summary; for the index,
// the whole list of calculators), in the reader's language, with the app's own classes so that it
// looks the same. The app removes it in the task in which it mounts (src/main.rs): no frame shows
// both, nothing moves. The shell has no data-* hooks: those mark the app's own markup.
//
// The shell also leaves the calculators' titles and summaries in both languages for the app, as
// `globalThis.impactsShellTexts` ({ en: [[key, text], …], cs: … }): the release build's wasm does
// not carry them a second time (tools/build.rs, src/i18n/mod.rs).
//
// The texts come from src/i18n/<lang>.txt, the list from the core crate
// (`cargo run -p impacts-core --example calculator_list`). The language is chosen as
// src/ui/language.rs chooses it (`lang=`, else the first Czech/Slovak or English browser tag).
//
//   import { shellScript } from './shell.mjs'; const js = shellScript(root);
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';

/** The id of the shell's root element, removed by the app when it mounts. */
export const SHELL_ID = 'shell';

const LANGS = ['en', 'cs'];
const SITE_KEYS = ['site.title', 'site.subtitle', 'site.search', 'site.search_placeholder', 'site.back', 'site.chapter', 'site.section', 'site.language', 'site.language.en', 'site.language.cs'];

/** The `key = value` entries of a language table. */
function table(root, lang) {
  const text = fs.readFileSync(path.join(root, 'src', 'i18n', `${lang}.txt`), 'utf8');
  const entries = new Map();
  for (const line of text.split('\n')) {
    if (!line || line.startsWith('#')) continue;
    const at = line.indexOf(' = ');
    if (at > 0) entries.set(line.slice(0, at), line.slice(at + 3));
  }
  return entries;
}

/** [chapter, section, id] of every calculator in index order, from the core crate. */
function calculators(root) {
  const out = execFileSync('cargo', ['run', '--quiet', '-p', 'impacts-core', '--example', 'calculator_list'], { cwd: root, encoding: 'utf8' });
  return out
    .trim()
    .split('\n')
    .map((line) => line.split('\t'));
}

/**
 * The shell's data, every text as written (the writer escapes what it puts into HTML; the app
 * reads the titles and summaries): per language the site's and the chapters' texts, and the list,
 * each calculator's entry [chapter, section, id] followed by its title and summary in every
 * language in the order of LANGS (side by side, gzip finds what they share: 0.2 KB less).
 */
function shellData(root) {
  const list = calculators(root);
  const texts = {};
  const calc = Object.fromEntries(list.map(([, , id]) => [id, []]));
  for (const lang of LANGS) {
    const t = table(root, lang);
    const get = (key) => {
      const v = t.get(key);
      if (v === undefined) throw new Error(`shell: ${lang}.txt has no ${key}`);
      return v;
    };
    const chapters = [...new Set(list.map(([chapter]) => chapter))];
    texts[lang] = {
      site: Object.fromEntries(SITE_KEYS.map((k) => [k, get(k)])),
      chapter: Object.fromEntries(chapters.map((c) => [c, get(`chapter.${c}`)])),
    };
    for (const [, , id] of list) calc[id].push(get(`${id}.title`), get(`${id}.summary`));
  }
  return { list: list.map(([chapter, section, id]) => [chapter, section, id, ...calc[id]]), texts };
}

/** The writer, run in the page (no imports: it is inlined as a classic script). */
function writeShell(D, SHELL_ID) {
  globalThis.impactsShellTexts = Object.fromEntries(
    D.langs.map((code, n) => [code, D.list.flatMap((e) => [[`${e[2]}.title`, e[3 + 2 * n]], [`${e[2]}.summary`, e[4 + 2 * n]]])]),
  );
  const q = new URLSearchParams(location.search);
  let lang = (q.get('lang') || '').trim().toLowerCase();
  if (!D.texts[lang]) {
    lang = 'en';
    for (const tag of navigator.languages?.length ? navigator.languages : [navigator.language || '']) {
      const primary = tag.split(/[-_]/)[0].toLowerCase();
      if (primary === 'cs' || primary === 'sk') {
        lang = 'cs';
        break;
      }
      if (primary === 'en') break;
    }
  }
  const esc = (text) => text.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');
  const T = D.texts[lang];
  // The site's texts as HTML.
  const s = Object.fromEntries(Object.entries(T.site).map(([key, text]) => [key, esc(text)]));
  const at = 3 + 2 * D.langs.indexOf(lang);
  const fill = (text, value) => text.replace('{0}', value);
  const calc = D.list.find(([, , id]) => id === q.get('c'));
  const embed = q.getAll('embed').some((v) => ['1', 'true', 'yes', ''].includes(v));
  const parts = ['inputs', 'results', 'plots', 'formulas'];
  const asked = q.getAll('show').flatMap((v) => v.split(',').map((p) => p.trim()));
  const shown = parts.filter((p) => asked.includes(p));
  const switchTo = (code) => {
    const p = new URLSearchParams(location.search);
    p.delete('lang');
    p.append('lang', code);
    return '?' + p.toString().replace(/&/g, '&amp;');
  };
  const languages = D.langs
    .map(
      (code, n) =>
        (n ? '<span class="sep" aria-hidden="true">|</span>' : '') +
        `<a href="${switchTo(code)}" hreflang="${code}" lang="${code}"${code === lang ? ' aria-current="true"' : ''} title="${s['site.language.' + code]}">${code.toUpperCase()}</a>`,
    )
    .join('');
  let main;
  if (calc) {
    const [chapter, section] = calc;
    const [title, summary] = calc.slice(at, at + 2);
    main =
      `<section class="calculator"><nav class="crumbs"><a href="./">← ${s['site.back']}</a><span class="crumb-chapter">` +
      `${fill(s['site.chapter'], chapter)} · ${fill(s['site.section'], esc(section))}</span></nav><h1>${esc(title)}</h1><p class="lead">${esc(summary)}</p></section>`;
    document.title = `${title} — ${T.site['site.title']}`;
  } else {
    const chapters = [...new Set(D.list.map(([chapter]) => chapter))];
    main =
      `<section class="index"><p class="lead">${s['site.subtitle']}</p><label class="search"><span>${s['site.search']}</span>` +
      `<input type="search" placeholder="${s['site.search_placeholder']}"></label>` +
      chapters
        .map(
          (chapter) =>
            `<div class="chapter"><h2><span class="chapter-no">${fill(s['site.chapter'], chapter)}</span>${esc(T.chapter[chapter])}</h2><ul class="cards">` +
            D.list
              .filter(([c]) => c === chapter)
              .map(
                (entry) =>
                  `<li><a class="card" href="?c=${entry[2]}"><span class="card-title">${esc(entry[at])}</span>` +
                  `<span class="card-section">${fill(s['site.section'], esc(entry[1]))}</span><span class="card-summary">${esc(entry[at + 1])}</span></a></li>`,
              )
              .join('') +
            '</ul></div>',
        )
        .join('');
  }
  document.documentElement.lang = lang;
  document.currentScript.insertAdjacentHTML(
    'afterend',
    `<div class="app" id="${SHELL_ID}"${embed ? ' data-embed=""' : ''} data-show="${(shown.length ? shown : parts).join(' ')}">` +
      `<header class="site-header"><a class="brand" href="./"><span class="brand-mark" aria-hidden="true">⟂</span>${s['site.title']}</a>` +
      `<div class="offline-status" role="status"></div><nav class="language-switch" aria-label="${s['site.language']}">${languages}</nav></header>` +
      `<main>${main}</main></div>`,
  );
}

/** The inline script that writes the shell (not minified). */
export function shellScript(root) {
  const data = { ...shellData(root), langs: LANGS };
  return `(${writeShell.toString()})(${JSON.stringify(data)}, ${JSON.stringify(SHELL_ID)});`;
}
