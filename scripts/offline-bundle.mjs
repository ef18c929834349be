// Trunk post-build hook (Trunk.toml): makes the built folder work both over
// HTTP from any path and opened from disk (file://), where browsers refuse
// module scripts, fetch() and subresource integrity.
//
// - Replaces Trunk's module loader with a classic inline script that, over
//   HTTP, imports the wasm-bindgen glue and starts the wasm as usual, and,
//   from disk, loads bslip-offline.js instead.
// - Writes bslip-offline.js: a classic script carrying the glue and the wasm
//   (base64) that starts them from blob: URLs, and the source of a classic
//   worker script with the glue inline. Only file:// pages load it.
// - Tells the page where its module is (window.bslipModuleUrls), so that its
//   Web Worker can load the same module.
// - Drops the integrity and preload attributes that break file:// loading.
// - In release builds: optimises the wasm (wasm-opt), minifies the
//   wasm-bindgen glue (terser) and shortens the import names in both
//   (scripts/minify-imports.mjs).
// - Writes bslip.html: the page, its CSS, icon, glue and wasm in one file.
// - Builds the lessons of www/lessons/ (copied to lessons/) into
//   bslip-lesson.js, so that they need no fetch, and starts that script on
//   lesson pages once the wasm listens: served from the file, from disk (and
//   in bslip.html) from a copy inline in the offline bundle.
import { readFileSync, writeFileSync, readdirSync } from 'node:fs';
import { basename, join } from 'node:path';
import { createRequire } from 'node:module';
import { execFileSync } from 'node:child_process';
import { minifyImports } from './minify-imports.mjs';

const dir = process.env.TRUNK_STAGING_DIR || process.argv[2];
if (!dir) throw new Error('TRUNK_STAGING_DIR is not set (run as a Trunk post_build hook)');
const htmlPath = join(dir, 'index.html');
let html = readFileSync(htmlPath, 'utf8');

const loader = /<script type="module">[\s\S]*?<\/script>/.exec(html);
if (!loader) throw new Error('no Trunk module loader in index.html');
// As Trunk wrote them: './name' with --public-url ./, '/name' by default (trunk serve).
const glueHref = /from '([^']+\.js)'/.exec(loader[0])?.[1];
const wasmHref = /module_or_path: '([^']+\.wasm)'/.exec(loader[0])?.[1];
if (!glueHref || !wasmHref) throw new Error('cannot find the glue and wasm names in the loader');
const glue = basename(glueHref), wasm = basename(wasmHref);

// JSON as a JS literal that is also safe inside an inline <script>.
const literal = (v) => JSON.stringify(v).replace(/</g, '\\u003c');

// The built-in lessons: every lessons/<name>.json (Trunk's copy of
// www/lessons/), as JSON text in bslip-lesson.js's BUILT_IN. The script
// checks them as any lesson; here only their JSON syntax, to fail the build.
const lessonDir = join(dir, 'lessons');
const builtIn = {};
for (const f of readdirSync(lessonDir).sort()) {
  const m = /^([a-z0-9-]{1,40})\.json$/.exec(f);
  if (!m) continue;
  const text = readFileSync(join(lessonDir, f), 'utf8');
  try {
    JSON.parse(text);
  } catch (e) {
    throw new Error(`www/lessons/${f} is not JSON: ${e.message}`);
  }
  builtIn[m[1]] = text;
}
if (!builtIn.paper) throw new Error('no lessons/paper.json (www/lessons/ copied by Trunk) to build in');
const lessonPath = join(dir, 'bslip-lesson.js');
const marker = '/* bslip:built-in-lessons */ {}';
let lessonSrc = readFileSync(lessonPath, 'utf8');
if (lessonSrc.split(marker).length !== 2) throw new Error(`bslip-lesson.js must hold ${marker} exactly once`);
lessonSrc = lessonSrc.replace(marker, () => `/* bslip:built-in-lessons */ ${literal(builtIn)}`);
if (/<\/script|<!--|<script/i.test(lessonSrc)) throw new Error('bslip-lesson.js cannot be inlined: it contains <script, </script or <!--');
writeFileSync(lessonPath, lessonSrc);
// Pages whose URL names a lesson (as web::url reads it: any lesson= key).
const isLesson = "new URLSearchParams(location.search).has('lesson')";

const boot = `<script>
(function () {
  var glue = ${JSON.stringify(glueHref)}, wasm = ${JSON.stringify(wasmHref)};
  var lesson = ${JSON.stringify(glueHref.replace(/[^/]*$/, 'bslip-lesson.js'))};
  if (location.protocol === 'file:') {
    var s = document.createElement('script');
    s.src = 'bslip-offline.js';
    document.head.appendChild(s);
    return;
  }
  var abs = function (u) { return new URL(u, document.baseURI).href; };
  window.bslipModuleUrls = { glue: abs(glue), wasm: abs(wasm) };
  // The English words (www/locales/en.ftl, not compiled into the wasm: 6 kB
  // gzip less to fetch before the page starts), fetched beside the module;
  // src/web/shell/i18n.rs reads window.bslipLocales.en at the start.
  var en = fetch(${JSON.stringify(glueHref.replace(/[^/]*$/, 'locales/en.ftl'))}).then(function (r) { return r.ok ? r.text() : ''; }, function () { return ''; });
  Promise.all([import(glue), en]).then(function (a) {
    (window.bslipLocales = window.bslipLocales || {}).en = a[1];
    return a[0].default({ module_or_path: wasm });
  }).then(function () {
    // The lesson script, once the page listens to its messages.
    if (!${isLesson}) return;
    var l = document.createElement('script');
    l.src = lesson;
    document.body.appendChild(l);
  });
})();
</script>`;
html = html.replace(loader[0], boot);
html = html.replace(/<link rel="(modulepreload|preload)"[^>]*>/g, '');
html = html.replace(/ integrity="[^"]*"/g, '').replace(/ crossorigin="[^"]*"/g, '');
writeFileSync(htmlPath, html);

// In release builds the wasm is optimised here, not by Trunk (index.html has
// data-wasm-opt="0"): binaryen's wasm-opt -O3 (tests/e2e/package.json), with
// --low-memory-unused, the assumption that no load or store reaches the
// first 1 KiB of memory. That holds for Rust's wasm32 output: the first
// 1 KiB lies below the stack or the data (wasm-ld's global base is 1024),
// and Rust never dereferences those addresses. It lets wasm-opt fold
// constant offsets into loads and stores: 1.1 kB gzip. The producers and
// target-features sections are tool metadata that browsers ignore.
if (process.env.TRUNK_PROFILE === 'release') {
  const root = process.env.TRUNK_SOURCE_DIR || process.cwd();
  const wasmOpt = join(root, 'tests/e2e/node_modules/.bin/wasm-opt');
  // BSLIP_WASM_OPT (e.g. -Oz) replaces -O3 for measurements (docs/performance.md).
  const level = process.env.BSLIP_WASM_OPT || '-O3';
  execFileSync(wasmOpt, [join(dir, wasm), level, '--low-memory-unused', '--strip-producers', '--strip-target-features', '-o', join(dir, wasm)], { stdio: 'inherit' });
}

// In release builds the glue is minified with terser (a package of
// tests/e2e, installed with binaryen's wasm-opt): 8.7 to 6.8 kB gzip. The two
// names the offline worker refers to stay, and the export is written back
// in wasm-bindgen's own form, which the checks below expect.
let glueSrc = readFileSync(join(dir, glue), 'utf8');
if (process.env.TRUNK_PROFILE === 'release') {
  const require = createRequire(join(process.env.TRUNK_SOURCE_DIR || process.cwd(), 'tests/e2e/package.json'));
  const { minify } = require('terser');
  const out = await minify(glueSrc, {
    module: true,
    compress: { passes: 2 },
    mangle: { reserved: ['initSync', '__wbg_init'] },
    format: { comments: false },
  });
  const minExport = /export\s*\{\s*initSync\s*,\s*__wbg_init\s+as\s+default\s*\}\s*;?\s*$/;
  if (!minExport.test(out.code)) throw new Error('terser changed the glue\'s export');
  glueSrc = out.code.replace(minExport, '\nexport { initSync, __wbg_init as default };\n');
  writeFileSync(join(dir, glue), glueSrc);
}
// In release builds the imports get short names in the wasm and the glue
// (scripts/minify-imports.mjs): 252 to 247 kB gzip for the two.
if (process.env.TRUNK_PROFILE === 'release') {
  const min = minifyImports(readFileSync(join(dir, wasm)), glueSrc);
  writeFileSync(join(dir, wasm), min.wasm);
  glueSrc = min.glue;
  writeFileSync(join(dir, glue), glueSrc);
}
const wasmB64 = readFileSync(join(dir, wasm)).toString('base64');

// The worker of a page opened from disk must be a classic script carrying
// the glue inline (there Chromium refuses module workers, and a worker cannot
// import the page's blob: URLs). The glue is an ES module; the page turns it
// into a classic script with these two exact replacements, checked here so
// that a new wasm-bindgen cannot break them silently.
const glueExport = 'export { initSync, __wbg_init as default };';
const count = (s, sub) => s.split(sub).length - 1;
if (count(glueSrc, glueExport) !== 1) throw new Error(`the glue does not end with ${glueExport}`);
if (count(glueSrc, 'import.meta.url') > 1) throw new Error('the glue uses import.meta.url more than once');
const rest = glueSrc.replace(glueExport, '').replace('import.meta.url', '');
if (/^\s*(import|export)\b/m.test(rest) || rest.includes('import.meta')) throw new Error('the glue has imports or exports beyond the known ones');

// Every language inline, English too (which the served page fetches beside
// the module), for pages that cannot fetch locales/{tag}.ftl
// (src/web/shell/i18n.rs reads window.bslipLocales first): Trunk's copy of
// www/locales/, the one source.
const localeDir = join(dir, 'locales');
const locales = {};
for (const f of readdirSync(localeDir).sort()) {
  const m = /^(.+)\.ftl$/.exec(f);
  if (m) locales[m[1]] = readFileSync(join(localeDir, f), 'utf8');
}
if (Object.keys(locales).length < 6 || !locales.en) throw new Error(`only ${Object.keys(locales)} in ${localeDir}`);

const offline = `// bslip for pages opened from disk: the wasm-bindgen glue and the wasm module
// inline, started from blob: URLs (scripts/offline-bundle.mjs).
(function () {
  window.bslipLocales = ${JSON.stringify(locales).replace(/</g, '\\u003c')};
  var glue = ${literal(glueSrc)};
  var b64 = "${wasmB64}";
  var bin = atob(b64), bytes = new Uint8Array(bin.length);
  for (var i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
  var glueUrl = URL.createObjectURL(new Blob([glue], { type: 'text/javascript' }));
  var wasmUrl = URL.createObjectURL(new Blob([bytes], { type: 'application/wasm' }));
  // The workers' classic script: the glue without its export, then a start
  // from the compiled module the page posts first, failing loudly like
  // the module worker of src/web/workers/spawn.rs (a failed start, no module,
  // no start in 15 s).
  var worker = glue.replace(${literal(glueExport)}, 'var bslipGlue = { initSync: initSync, default: __wbg_init };')
    .replace('import.meta.url', 'self.location.href') +
    "\\nvar fail = function (err) { setTimeout(function () { throw err; }); };" +
    "\\nvar late = setTimeout(function () { fail(new Error('it did not start within 15 s')); }, 15000);" +
    "\\nself.onmessageerror = function () { fail(new Error('the wasm module could not be received')); };" +
    "\\nself.onmessage = function (e) { self.onmessage = null;" +
    " bslipGlue.default({ module_or_path: e.data }).then(function () { clearTimeout(late); }, fail); };\\n";
  window.bslipModuleUrls = { glue: glueUrl, wasm: wasmUrl, worker: worker };
  // bslip-lesson.js with its built-in lessons, run on lesson pages once the
  // page listens to its messages.
  var lesson = function () {
${lessonSrc}
  };
  var go = function () {
    import(glueUrl).then(function (m) { return m.default({ module_or_path: bytes }); }).then(function () {
      if (${isLesson}) lesson();
    });
  };
  if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', go);
  else go();
})();
`;
writeFileSync(join(dir, 'bslip-offline.js'), offline);

// bslip.html: the whole page in one file (CSS, icon, glue and wasm inline)
// that needs no folder and makes no request: for a USB stick, an upload to
// a learning-management system, an e-mail attachment.
const asset = (re, what) => {
  const m = re.exec(html);
  if (!m) throw new Error(`no ${what} link in index.html`);
  return m;
};
const css = asset(/<link rel="stylesheet" href="([^"]+\.css)"\/?>/, 'stylesheet');
const icon = asset(/<link rel="icon" href="([^"]+\.svg)"\/?>/, 'icon');
const cssSrc = readFileSync(join(dir, basename(css[1])), 'utf8');
if (/<\/style/i.test(cssSrc)) throw new Error('the stylesheet contains </style');
const iconUrl = 'data:image/svg+xml;base64,' + readFileSync(join(dir, basename(icon[1]))).toString('base64');
let single = html
  .replace(css[0], () => `<style>\n${cssSrc}</style>`)
  .replace(icon[0], () => `<link rel="icon" href="${iconUrl}">`)
  .replace(boot, '')
  .replace('</body>', () => `<script>\n${offline}</script>\n</body>`);
if (/\b(src|href)="(?!data:|#)/.test(single.replace(/<script>[\s\S]*?<\/script>/g, ''))) {
  throw new Error('bslip.html still refers to a file');
}
writeFileSync(join(dir, 'bslip.html'), single);
const kib = (n) => `${(n / 1024).toFixed(0)} KiB`;
console.log(`offline-bundle: ${glue} + ${wasm} → index.html loader, bslip-offline.js (${kib(offline.length)}), bslip.html (${kib(single.length)})`);
