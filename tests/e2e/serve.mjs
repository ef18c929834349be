// A static file server on loopback for the built page (dist/), with the MIME
// types the page needs. No network beyond 127.0.0.1.
import { createServer } from 'node:http';
import { readFile, stat } from 'node:fs/promises';
import { extname, join, normalize, sep } from 'node:path';

const TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.wasm': 'application/wasm',
  '.css': 'text/css; charset=utf-8',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.json': 'application/json',
};

/**
 * `script` inserted into `html` as the first script it runs (after its
 * `<meta charset>`, which must stay within the first 1024 bytes).
 */
export function injectHtml(html, script) {
  const tag = `<script>${script}</script>`;
  const meta = /<meta charset[^>]*>/i.exec(html);
  if (meta) return html.slice(0, meta.index + meta[0].length) + tag + html.slice(meta.index + meta[0].length);
  const head = /<head[^>]*>/i.exec(html);
  return head ? html.slice(0, head.index + head[0].length) + tag + html.slice(head.index + head[0].length) : tag + html;
}

/**
 * Serves `root` under the URL prefix `base` (e.g. "/course/lab/"); resolves
 * to {url, close, requests}. With `inject` ({hook, init(id)}), every HTML
 * file gets `hook` as its first script, and a URL under `/__init/<id>/`
 * serves the same files with `init(id)`'s scripts too (the prefix is not
 * part of the paths in `requests`): the init scripts of engines that cannot
 * run a script before the page's own.
 */
export async function serve(root, base = '/', { inject } = {}) {
  const requests = [];
  const server = createServer(async (req, res) => {
    let path = decodeURIComponent(new URL(req.url, 'http://x').pathname);
    let scripts = inject ? inject.hook : '';
    const init = /^\/__init\/(\d+)(\/.*)$/.exec(path);
    if (init && inject) {
      scripts += inject.init(init[1]);
      path = init[2];
    }
    requests.push(path);
    if (!path.startsWith(base)) { res.writeHead(404); res.end(); return; }
    let rel = path.slice(base.length) || 'index.html';
    const file = normalize(join(root, rel));
    if (!file.startsWith(normalize(root) + sep) && file !== normalize(root)) { res.writeHead(403); res.end(); return; }
    try {
      let f = file;
      if ((await stat(f)).isDirectory()) f = join(f, 'index.html');
      let body = await readFile(f);
      if (scripts && extname(f) === '.html') body = injectHtml(body.toString('utf8'), scripts);
      res.writeHead(200, { 'content-type': TYPES[extname(f)] || 'application/octet-stream', 'cache-control': 'no-store' });
      res.end(body);
    } catch {
      res.writeHead(404); res.end();
    }
  });
  await new Promise((ok) => server.listen(0, '127.0.0.1', ok));
  const { port } = server.address();
  return { url: `http://127.0.0.1:${port}${base}`, close: () => new Promise((ok) => server.close(ok)), requests };
}
