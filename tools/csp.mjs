// The page's Content-Security-Policy, written into a built site's index.html as a <meta> (by
// tools/post-build.mjs in release builds, after the last change to the inline script; and by a
// test that makes a second build from the first as a release would).
//
// The browser itself then refuses every request, script, style, image, font, frame and worker that
// does not come from the page's own origin, so no data can leave the page. 'wasm-unsafe-eval' lets
// the module compile its WebAssembly (and the unpacking module its decoder); the inline scripts
// (the page shell painted before the wasm, the module script that starts the app) run, and the
// inline stylesheets apply, by their hashes; images may also be data: URLs (the empty favicon).
// No plugins, no <base>, no form submission, no frames inside the page. frame-ancestors, which a
// <meta> cannot set, stays open on purpose: course pages on any site may embed a calculator.
import crypto from 'node:crypto';
import fs from 'node:fs';
import path from 'node:path';

/** The CSP source expressions of `texts` by their SHA-256 hashes. */
export const hashes = (texts) => texts.map((text) => `'sha256-${crypto.createHash('sha256').update(text, 'utf8').digest('base64')}'`);

/** The policy for a page whose inline scripts are `scripts` and inline stylesheets `styles` (their texts). */
export function policy(scripts, styles) {
  return [
    "default-src 'none'",
    `script-src 'self' ${hashes(scripts).join(' ')} 'wasm-unsafe-eval'`,
    ['style-src', "'self'", ...hashes(styles)].join(' '),
    "img-src 'self' data:",
    "font-src 'self'",
    "connect-src 'self'",
    "worker-src 'self'",
    "manifest-src 'self'",
    "frame-src 'none'",
    "object-src 'none'",
    "base-uri 'none'",
    "form-action 'none'",
  ].join('; ');
}

/** The texts of the inline <script> elements of `html` (those without src). */
export function inlineScripts(html) {
  return [...html.matchAll(/<script(?![^>]*\bsrc=)[^>]*>([\s\S]*?)<\/script>/g)].map((m) => m[1]);
}

/** The texts of the <style> elements of `html`. */
export function inlineStyles(html) {
  return [...html.matchAll(/<style[^>]*>([\s\S]*?)<\/style>/g)].map((m) => m[1]);
}

const META = /<meta http-equiv="?Content-Security-Policy"? content="[^"]*">/gi;

/**
 * Writes the policy of `dir`/index.html into it, as the first element after <meta charset>,
 * replacing one written before; returns the numbers of inline scripts and stylesheets it names.
 */
export function writePolicy(dir) {
  const file = path.join(dir, 'index.html');
  const index = fs.readFileSync(file, 'utf8').replace(META, '');
  const scripts = inlineScripts(index);
  if (!scripts.length) throw new Error(`csp: no inline script in ${file}`);
  const styles = inlineStyles(index);
  const charset = index.match(/<meta charset="?utf-8"?>/i);
  if (!charset) throw new Error(`csp: no <meta charset> in ${file}`);
  const meta = `<meta http-equiv=Content-Security-Policy content="${policy(scripts, styles)}">`;
  fs.writeFileSync(file, index.replace(charset[0], charset[0] + meta));
  return { scripts: scripts.length, styles: styles.length };
}
