// Short import names for the release wasm and its wasm-bindgen glue (used by
// scripts/offline-bundle.mjs).
//
// wasm-bindgen names each import of the wasm after the JS function it calls
// plus a 16-digit hash (`__wbg_save_1375b4c2f3596b8b`), under the module
// name './bslip-web_bg.js'. The hashes do not compress: the ~200 names cost
// about 6 kB gzip, once in the wasm's import section and once in the glue's
// import object. This renames every import to `_a`, `_b`, … under the
// module 'w', in both files. Only the import section's names change; the
// code, the exports and every other section are copied byte for byte.
//
// Checked, so that a new wasm-bindgen cannot break it silently: every import
// comes from one module and is a function, every old name occurs exactly
// once in the glue (as the key of its import function), and the module
// name exactly once (as the key of the import object).

const LETTERS = 'abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ';

/** The `i`-th short name: _a … _Z, _aa, _ab, … */
export function shortName(i) {
  let s = '';
  for (let n = i; ; n = Math.floor(n / LETTERS.length) - 1) {
    s = LETTERS[n % LETTERS.length] + s;
    if (n < LETTERS.length) break;
  }
  return '_' + s;
}

function uleb(n) {
  const out = [];
  do {
    let b = n & 0x7f;
    n >>>= 7;
    if (n) b |= 0x80;
    out.push(b);
  } while (n);
  return Buffer.from(out);
}

function name(s) {
  const b = Buffer.from(s, 'utf8');
  return Buffer.concat([uleb(b.length), b]);
}

/**
 * `wasm` (a Buffer) and `glue` (its wasm-bindgen JS) with short import
 * names; throws if either does not have the expected form.
 */
export function minifyImports(wasm, glue) {
  if (wasm.readUInt32LE(0) !== 0x6d736100 || wasm.readUInt32LE(4) !== 1) throw new Error('not a wasm module (version 1)');
  let p = 8;
  const read = () => {
    let r = 0;
    let shift = 0;
    let b;
    do {
      b = wasm[p++];
      r += (b & 0x7f) * 2 ** shift;
      shift += 7;
    } while (b & 0x80);
    return r;
  };
  const text = () => {
    const len = read();
    const s = wasm.subarray(p, p + len).toString('utf8');
    p += len;
    return s;
  };
  const out = [wasm.subarray(0, 8)];
  const renames = [];
  let module = null;
  while (p < wasm.length) {
    const start = p;
    const id = wasm[p++];
    const size = read();
    const end = p + size;
    if (id !== 2) {
      out.push(wasm.subarray(start, end));
      p = end;
      continue;
    }
    const count = read();
    const parts = [uleb(count)];
    for (let i = 0; i < count; i++) {
      const mod = text();
      const field = text();
      if (module === null) module = mod;
      if (mod !== module) throw new Error(`imports from two modules: ${module}, ${mod}`);
      const desc = p;
      if (wasm[p++] !== 0) throw new Error(`import ${field} is not a function`);
      read(); // its type index
      renames.push([field, shortName(i)]);
      parts.push(name('w'), name(shortName(i)), wasm.subarray(desc, p));
    }
    if (p !== end) throw new Error('the import section does not end where its size says');
    const section = Buffer.concat(parts);
    out.push(Buffer.from([2]), uleb(section.length), section);
  }
  if (module === null) throw new Error('the wasm has no imports');
  let js = glue;
  for (const [old, short] of renames) {
    if (!/^[A-Za-z_$][\w$]*$/.test(old)) throw new Error(`import name ${old} is not an identifier`);
    const re = new RegExp(`(?<![\\w$])${old.replace(/\$/g, '\\$')}(?![\\w$])`, 'g');
    const n = (js.match(re) || []).length;
    if (n !== 1) throw new Error(`the glue names import ${old} ${n} times, not once`);
    js = js.replace(re, short);
  }
  const keys = [JSON.stringify(module), `'${module}'`].map((k) => [k, js.split(k).length - 1]);
  const found = keys.filter(([, n]) => n > 0);
  if (found.length !== 1 || found[0][1] !== 1) throw new Error(`the glue names the import module ${module} ${JSON.stringify(keys)} times, not once`);
  js = js.replace(found[0][0], '"w"');
  return { wasm: Buffer.concat(out), glue: js, count: renames.length };
}
