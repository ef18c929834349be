// Trunk post-build hook (Trunk.toml): makes the built folder work both over
// HTTP from any path and opened from disk (file://), where browsers refuse
// module scripts, fetch() and subresource integrity.
//
// - Replaces Trunk's module loader with a classic inline script that, over
//   HTTP, imports the wasm-bindgen glue and starts the wasm as usual, and,
//   from disk, loads bslip-offline.js instead.
// - Writes bslip-offline.js: a classic script carrying the glue and the wasm
//   (base64) that starts them from blob: URLs. Only file:// pages load it.
// - Tells the page where its module is (window.bslipModuleUrls), so that its
//   Web Worker can load the same module.
// - Drops the integrity and preload attributes that break file:// loading.
import { readFileSync, writeFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';

const dir = process.env.TRUNK_STAGING_DIR || process.argv[2];
if (!dir) throw new Error('TRUNK_STAGING_DIR is not set (run as a Trunk post_build hook)');
const htmlPath = join(dir, 'index.html');
let html = readFileSync(htmlPath, 'utf8');

const loader = /<script type="module">[\s\S]*?<\/script>/.exec(html);
if (!loader) throw new Error('no Trunk module loader in index.html');
const glue = /from '\.\/([^']+\.js)'/.exec(loader[0])?.[1];
const wasm = /module_or_path: '\.\/([^']+\.wasm)'/.exec(loader[0])?.[1];
if (!glue || !wasm) throw new Error('cannot find the glue and wasm names in the loader');

const boot = `<script>
(function () {
  var glue = ${JSON.stringify('./' + glue)}, wasm = ${JSON.stringify('./' + wasm)};
  if (location.protocol === 'file:') {
    var s = document.createElement('script');
    s.src = 'bslip-offline.js';
    document.head.appendChild(s);
    return;
  }
  var abs = function (u) { return new URL(u, document.baseURI).href; };
  window.bslipModuleUrls = { glue: abs(glue), wasm: abs(wasm) };
  import(glue).then(function (m) { return m.default({ module_or_path: wasm }); });
})();
</script>`;
html = html.replace(loader[0], boot);
html = html.replace(/<link rel="(modulepreload|preload)"[^>]*>/g, '');
html = html.replace(/ integrity="[^"]*"/g, '').replace(/ crossorigin="[^"]*"/g, '');
writeFileSync(htmlPath, html);

const glueSrc = readFileSync(join(dir, glue), 'utf8');
const wasmB64 = readFileSync(join(dir, wasm)).toString('base64');
const offline = `// bslip for pages opened from disk: the wasm-bindgen glue and the wasm module inline.
(function () {
  var glue = ${JSON.stringify(glueSrc)};
  var b64 = "${wasmB64}";
  var bin = atob(b64), bytes = new Uint8Array(bin.length);
  for (var i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
  var glueUrl = URL.createObjectURL(new Blob([glue], { type: 'text/javascript' }));
  var wasmUrl = URL.createObjectURL(new Blob([bytes], { type: 'application/wasm' }));
  window.bslipModuleUrls = { glue: glueUrl, wasm: wasmUrl };
  import(glueUrl).then(function (m) { return m.default({ module_or_path: bytes }); });
})();
`;
writeFileSync(join(dir, 'bslip-offline.js'), offline);
console.log(`offline-bundle: ${glue} + ${wasm} → index.html loader, bslip-offline.js (${(offline.length / 1024).toFixed(0)} KiB)`);
