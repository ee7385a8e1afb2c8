// The page's Content-Security-Policy: only the page's own scripts (its files, and inline
// scripts by their sha256), its own wasm, styles and fetches. `withPolicy` puts it in a
// page's <meta>; scripts/post-build.mjs applies it to the built index.html, and
// scripts/offline.mjs to the one-file page (whose inline styles are allowed by hash too).
import { createHash } from 'node:crypto';

const sha256 = (text) => `'sha256-${createHash('sha256').update(text, 'utf8').digest('base64')}'`;

/** The hashes of `html`'s inline elements of `tag` (`script` or `style`), as CSP sources. */
function inlineHashes(html, tag) {
  const hashes = [];
  for (const m of html.matchAll(new RegExp(`<${tag}(\\s[^>]*)?>([\\s\\S]*?)</${tag}>`, 'g'))) {
    if (/\ssrc=/.test(m[1] || '')) continue;
    hashes.push(sha256(m[2]));
  }
  return hashes;
}

/**
 * `html` with its policy as the first element after `<meta charset="utf-8">`. `onePage`: the
 * one-file page, which loads nothing (no 'self': its styles and scripts are all inline, by hash;
 * it fetches nothing and starts no worker).
 */
export function withPolicy(html, { onePage = false } = {}) {
  if (html.includes('http-equiv="Content-Security-Policy"')) return html;
  const scripts = inlineHashes(html, 'script').join(' ');
  const policy = (onePage
    ? [
      "default-src 'none'",
      `script-src 'wasm-unsafe-eval' ${scripts}`,
      `style-src ${inlineHashes(html, 'style').join(' ')}`,
      'img-src data: blob:',
      "connect-src 'none'",
      "worker-src 'none'",
    ]
    : [
      "default-src 'self'",
      `script-src 'self' 'wasm-unsafe-eval' ${scripts}`.trim(),
      "style-src 'self'",
      "img-src 'self' data: blob:",
      "connect-src 'self'",
    ]).concat(["object-src 'none'", "base-uri 'none'", "form-action 'none'"]).join('; ');
  const charset = '<meta charset="utf-8">';
  const at = html.indexOf(charset);
  if (at < 0) throw new Error('no <meta charset="utf-8"> to put the policy after');
  const end = at + charset.length;
  return `${html.slice(0, end)}\n  <meta http-equiv="Content-Security-Policy" content="${policy}">${html.slice(end)}`;
}
