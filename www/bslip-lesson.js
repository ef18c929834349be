// Guided scenes (lesson=paper&scene=4): run only when the page's URL names a
// lesson, so the page's wasm carries none of it. The page's loader
// (scripts/offline-bundle.mjs) starts it once the wasm listens: served, it
// loads this file beside the page; opened from disk (dist/index.html, or
// dist/bslip.html alone), it runs the copy inline in the offline bundle.
//
// The built-in lessons (www/lessons/*.json, e.g. paper) are part of this
// script (the build writes them into BUILT_IN), so they need no fetch and
// work from disk. Another lesson (lessons/<name>.json beside the page, or a
// .json URL of the page's own site) is fetched, which a page opened from
// disk cannot do: it says so. A lesson is checked field by field; a bad one
// is refused with a message naming the line (JSON syntax) or the field
// (scenes[3].question: expected a string). A scene drives the page through
// its own message API (docs/embedding.md): bslip:preset, bslip:set,
// bslip:panels, bslip:theme, bslip:play/pause, so its parameters get the
// same ranges, clamping and notices as a link. Text is set as text, never
// as HTML. Next and Back (buttons, PageDown/PageUp, ] and [) move between
// scenes and keep scene= in the URL.
(function () {
  'use strict';
  // The built-in lessons by name, as the JSON text of www/lessons/<name>.json.
  // Empty in the source: the build (scripts/offline-bundle.mjs) fills it in.
  const BUILT_IN = /* bslip:built-in-lessons */ {};
  const FORMAT = 1;
  const MAX_SCENES = 30, MAX_PARAGRAPHS = 6, MAX_TEXT = 800;
  const SET_KEYS = ['alpha', 'k', 'energy', 'gait', 'start', 'y', 'speed', 'preset', 'autoplay', 'theme'];
  const PANELS = 'controls,readouts,stage,plots,pattern,map';
  const $ = (id) => document.getElementById(id);
  const query = new URLSearchParams(location.search);
  // A key given more than once counts with its last value, as the page reads
  // its URL (bslip::embed::url::last_wins).
  const last = (k) => { const all = query.getAll(k); return all.length ? all[all.length - 1] : null; };
  const name = (last('lesson') || '').trim();
  const shortName = name.slice(0, 60);

  function fail(message) {
    const sec = $('lesson');
    sec.hidden = false;
    sec.dataset.error = message;
    $('lesson-title').textContent = 'Lesson ' + shortName;
    $('lesson-count').textContent = 'not loaded';
    $('lesson-scene').textContent = 'This lesson cannot be shown';
    $('lesson-text').replaceChildren(Object.assign(document.createElement('p'), { textContent: message, role: 'alert' }));
    for (const id of ['lesson-try', 'lesson-question']) $(id).textContent = '–';
    for (const id of ['lesson-back', 'lesson-next']) $(id).disabled = true;
  }

  // The file's URL: a plain name is lessons/<name>.json; otherwise a .json of this site.
  function resolve(n) {
    const plain = /^[a-z0-9-]{1,40}$/.test(n);
    let u;
    try {
      u = new URL(plain ? `lessons/${n}.json` : n, location.href);
    } catch (e) {
      throw new Error('lesson: not a file name or URL');
    }
    if (u.origin !== location.origin || u.origin === 'null') throw new Error("lesson: only lesson files from this page's own site are allowed");
    if (!u.pathname.endsWith('.json')) throw new Error('lesson: expected a lesson name (e.g. paper) or a .json file');
    return u.href;
  }

  // --- The lesson file, checked ------------------------------------------------

  function text(obj, key, at, optional) {
    const v = obj[key];
    if (v === undefined || v === null) {
      if (optional) return null;
      throw new Error(`${at}: missing`);
    }
    if (typeof v !== 'string') throw new Error(`${at}: expected a string`);
    if (!v.trim()) throw new Error(`${at}: empty`);
    if (v.length > MAX_TEXT) throw new Error(`${at}: longer than ${MAX_TEXT} characters`);
    return v;
  }

  // "a=1&b=x" as pairs (plain names and numbers).
  function pairs(q, at) {
    return q.split('&').filter(Boolean).map((p) => {
      const i = p.indexOf('=');
      const [k, v] = i < 0 ? [p, ''] : [p.slice(0, i), p.slice(i + 1)];
      if (!SET_KEYS.includes(k)) throw new Error(`${at}: unknown parameter ${JSON.stringify(k.slice(0, 40))} (allowed: ${SET_KEYS.join(', ')})`);
      return [k, v];
    });
  }

  function scene(s, at) {
    if (!s || typeof s !== 'object' || Array.isArray(s)) throw new Error(`${at}: expected an object`);
    const out = { title: text(s, 'title', `${at}.title`) };
    const set = text(s, 'set', `${at}.set`, true);
    out.set = set ? pairs(set, `${at}.set`) : [];
    out.panels = text(s, 'panels', `${at}.panels`, true);
    if (!Array.isArray(s.text) || s.text.length < 1 || s.text.length > MAX_PARAGRAPHS) throw new Error(`${at}.text: expected a list of 1 to ${MAX_PARAGRAPHS} paragraphs`);
    out.text = s.text.map((p, j) => {
      if (typeof p !== 'string' || !p.trim() || p.length > MAX_TEXT) throw new Error(`${at}.text[${j}]: expected a sentence of at most ${MAX_TEXT} characters`);
      return p;
    });
    out.try = text(s, 'try', `${at}.try`, true);
    if (out.try !== null && !/^[a-z0-9-]{1,40}$/.test(out.try)) throw new Error(`${at}.try: expected an element id (a-z, 0-9, -), e.g. "push"`);
    out.tryText = text(s, 'try_text', `${at}.try_text`, true);
    out.question = text(s, 'question', `${at}.question`);
    return out;
  }

  /** The lesson in `src` (JSON text), or an Error naming the line or the field. */
  function parse(src) {
    if (src.length > 200000) throw new Error('the lesson file is larger than 200 kB');
    let v;
    try {
      v = JSON.parse(src);
    } catch (e) {
      // The line of the error, from the offset the engine reports.
      const m = /position (\d+)/.exec(e.message);
      const line = m ? src.slice(0, +m[1]).split('\n').length : null;
      throw new Error(`not JSON${line ? ` (line ${line})` : ''}: ${e.message}`);
    }
    if (!v || typeof v !== 'object' || Array.isArray(v)) throw new Error('the lesson file must be a JSON object {"lesson": 1, "title": …, "scenes": […]}');
    if (v.lesson !== FORMAT) throw new Error(`lesson: expected ${FORMAT} (the file format's version)`);
    const title = text(v, 'title', 'title');
    if (!Array.isArray(v.scenes) || v.scenes.length < 1 || v.scenes.length > MAX_SCENES) throw new Error(`scenes: expected a list of 1 to ${MAX_SCENES} scenes`);
    return { title, scenes: v.scenes.map((s, i) => scene(s, `scenes[${i}]`)) };
  }

  // --- Showing a scene --------------------------------------------------------

  let lesson = null, at = 0;
  // A message event of the page's own origin, dispatched on its own window:
  // unlike postMessage it also reaches a page opened from disk (whose opaque
  // origin no target origin names), and, with no source, it is not answered
  // (the page would answer its own bslip:error replies forever).
  const post = (msg) => window.dispatchEvent(new MessageEvent('message', { data: Object.assign({ version: 1 }, msg), origin: location.origin }));

  function show() {
    const s = lesson.scenes[at], n = lesson.scenes.length;
    // The last value of a key, as in a URL.
    const get = (k) => { let v = null; for (const [key, x] of s.set) if (key === k) v = x; return v; };
    // The preset first, then the values (they override it), then the view.
    if (get('preset') !== null) post({ type: 'bslip:preset', name: get('preset') });
    const params = {};
    for (const [k, v] of s.set) if (!['preset', 'autoplay', 'theme'].includes(k)) params[k] = v;
    if (Object.keys(params).length) post({ type: 'bslip:set', params });
    if (get('theme') !== null) post({ type: 'bslip:theme', name: get('theme') });
    post({ type: 'bslip:panels', list: s.panels || PANELS });
    if (get('autoplay') !== null) post({ type: get('autoplay') === '0' ? 'bslip:pause' : 'bslip:play' });
    const sec = $('lesson');
    sec.hidden = false;
    sec.dataset.scene = String(at + 1);
    $('lesson-title').textContent = lesson.title;
    $('lesson-count').textContent = `scene ${at + 1} of ${n}`;
    $('lesson-scene').textContent = s.title;
    $('lesson-text').replaceChildren(...s.text.map((p) => Object.assign(document.createElement('p'), { textContent: p })));
    for (const e of document.querySelectorAll('.lesson-highlight')) e.classList.remove('lesson-highlight');
    const target = s.try && $(s.try);
    if (target) target.classList.add('lesson-highlight');
    $('lesson-try').textContent = s.tryText || s.try || '–';
    $('lesson-question').textContent = s.question;
    $('lesson-back').disabled = at === 0;
    $('lesson-next').disabled = at + 1 === n;
    const u = new URL(location.href);
    u.searchParams.set('scene', String(at + 1));
    history.replaceState(null, '', u.href);
  }

  function go(by) {
    if (!lesson) return;
    const to = Math.min(Math.max(at + by, 0), lesson.scenes.length - 1);
    if (to === at) return;
    at = to;
    show();
  }

  $('lesson-back').addEventListener('click', () => go(-1));
  $('lesson-next').addEventListener('click', () => go(1));
  document.addEventListener('keydown', (e) => {
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    const a = document.activeElement;
    const tag = a ? a.tagName.toLowerCase() : '';
    if (tag === 'textarea' || (tag === 'input' && a.type !== 'range')) return;
    const by = { PageDown: 1, ']': 1, PageUp: -1, '[': -1 }[e.key];
    if (!by) return;
    e.preventDefault();
    go(by);
  });

  // The lesson's JSON text: built in, or fetched from the page's own site.
  async function source() {
    if (Object.prototype.hasOwnProperty.call(BUILT_IN, name)) return BUILT_IN[name];
    const builtIn = Object.keys(BUILT_IN).map((n) => `lesson=${n}`).join(', ');
    if (location.protocol === 'file:') {
      throw new Error('opened from disk (file://), this page cannot read lesson files: serve the folder over HTTP'
        + ' (e.g. run python3 -m http.server in it and open the page at http://localhost:8000/)'
        + (builtIn ? `; ${builtIn} ${builtIn.includes(',') ? 'are built in and work' : 'is built in and works'} from disk` : ''));
    }
    const r = await fetch(resolve(name));
    if (!r.ok) throw new Error(`cannot load the file (HTTP ${r.status})`);
    return r.text();
  }

  async function start() {
    lesson = parse(await source());
    const n = lesson.scenes.length;
    const wanted = last('scene');
    at = 0;
    if (wanted !== null) {
      const i = Number(wanted.trim());
      if (Number.isInteger(i) && i >= 1 && i <= n) at = i - 1;
      else $('lesson-note').textContent = `ignored scene: expected 1–${n}`;
    }
    show();
  }

  start().catch((e) => fail(`lesson ${shortName}: ${e.message}`));
})();
