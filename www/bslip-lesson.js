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
//
// Languages: any text of a lesson (its title, a scene's title, text,
// try_text and question) is either plain (one language, shown whatever the
// page's language) or an object of languages, {"en": "…", "de": "…"} (for
// text: {"en": ["…", "…"], "de": […]}), keys BCP 47 tags. The page's
// language is <html lang> (the page sets it; docs/translating.md): a scene
// shows the exact tag, else the same language in another region or script
// (pt for pt-BR, zh for zh-Hans), else English, else the lesson's first
// language. When <html lang> changes, the scene's text changes and nothing
// else (the run, the parameters and the panels stay). The lesson box's own
// words (scene 2 of 6, …) come from the page's catalogue through
// window.bslipText(id, args) when the page offers it, else in English.
(function () {
  'use strict';
  // The built-in lessons by name, as the JSON text of www/lessons/<name>.json.
  // Empty in the source: the build (scripts/offline-bundle.mjs) fills it in.
  const BUILT_IN = /* bslip:built-in-lessons */ {};
  const FORMAT = 1;
  const MAX_SCENES = 30, MAX_PARAGRAPHS = 6, MAX_TEXT = 800;
  const SET_KEYS = ['alpha', 'k', 'energy', 'gait', 'start', 'y', 'speed', 'preset', 'autoplay', 'theme'];
  const PANELS = 'controls,readouts,stage,plots,pattern,map';
  const LANG_TAG = /^[a-z]{2,3}(-[A-Za-z0-9]{2,8}){0,3}$/;
  const $ = (id) => document.getElementById(id);
  // The lesson box's words: the page's catalogue (www/locales/*.ftl, the
  // lesson-* messages) when it offers window.bslipText, else English.
  const ENGLISH = {
    'lesson-count': (a) => `scene ${a.scene} of ${a.scenes}`,
    'lesson-failed-title': (a) => `Lesson ${a.name}`,
    'lesson-not-loaded': () => 'not loaded',
    'lesson-cannot-show': () => 'This lesson cannot be shown',
    'lesson-ignored-scene': (a) => `ignored scene: expected 1–${a.scenes}`,
  };
  function t(id, args = {}) {
    let s;
    try {
      s = typeof window.bslipText === 'function' ? window.bslipText(id, args) : undefined;
    } catch (e) {
      s = undefined;
    }
    return typeof s === 'string' && s ? s : ENGLISH[id](args);
  }
  /** The page's language: <html lang>, English if it names none. */
  const pageLang = () => (document.documentElement.lang || 'en').trim() || 'en';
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
    $('lesson-title').textContent = t('lesson-failed-title', { name: shortName });
    $('lesson-count').textContent = t('lesson-not-loaded');
    $('lesson-scene').textContent = t('lesson-cannot-show');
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

  // A text field's checks: a sentence, or (for text) a list of paragraphs.
  function sentence(v, at) {
    if (typeof v !== 'string') throw new Error(`${at}: expected a string`);
    if (!v.trim()) throw new Error(`${at}: empty`);
    if (v.length > MAX_TEXT) throw new Error(`${at}: longer than ${MAX_TEXT} characters`);
    return v;
  }
  function paragraphs(v, at) {
    if (!Array.isArray(v) || v.length < 1 || v.length > MAX_PARAGRAPHS) throw new Error(`${at}: expected a list of 1 to ${MAX_PARAGRAPHS} paragraphs`);
    return v.map((p, j) => {
      if (typeof p !== 'string' || !p.trim() || p.length > MAX_TEXT) throw new Error(`${at}[${j}]: expected a sentence of at most ${MAX_TEXT} characters`);
      return p;
    });
  }

  // obj[key] as a text in one language or several: {plain: v} or {langs: [[tag, v], …]}.
  function localized(obj, key, at, check, optional) {
    const v = obj[key];
    if (v === undefined || v === null) {
      if (optional) return null;
      throw new Error(`${at}: missing`);
    }
    if (typeof v !== 'object' || Array.isArray(v)) return { plain: check(v, at) };
    const langs = Object.keys(v);
    if (!langs.length) throw new Error(`${at}: expected a text or an object of languages, e.g. {"en": "…", "de": "…"}`);
    return {
      langs: langs.map((tag) => {
        if (!LANG_TAG.test(tag)) throw new Error(`${at}: ${JSON.stringify(tag.slice(0, 20))} is not a language tag (e.g. "en", "de", "pt-BR", "zh-Hans")`);
        return [tag, check(v[tag], `${at}.${tag}`)];
      }),
    };
  }
  const text = (obj, key, at, optional) => localized(obj, key, at, sentence, optional);

  /** The text of `loc` for the page language `lang`: the exact tag, the same
   * language (pt for pt-BR), English, the first. */
  function pick(loc, lang) {
    if (!loc) return null;
    if ('plain' in loc) return loc.plain;
    const low = lang.toLowerCase(), primary = low.split('-')[0];
    const find = (f) => loc.langs.find(([tag]) => f(tag.toLowerCase()));
    const hit = find((tag) => tag === low) || find((tag) => tag.split('-')[0] === primary)
      || find((tag) => tag === 'en') || find((tag) => tag.split('-')[0] === 'en') || loc.langs[0];
    return hit[1];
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

  // A field that is one string in every language (parameters, panels, ids).
  function plain(obj, key, at, optional) {
    const v = obj[key];
    if (v === undefined || v === null) {
      if (optional) return null;
      throw new Error(`${at}: missing`);
    }
    return sentence(v, at);
  }

  function scene(s, at) {
    if (!s || typeof s !== 'object' || Array.isArray(s)) throw new Error(`${at}: expected an object`);
    const out = { title: text(s, 'title', `${at}.title`) };
    const set = plain(s, 'set', `${at}.set`, true);
    out.set = set ? pairs(set, `${at}.set`) : [];
    out.panels = plain(s, 'panels', `${at}.panels`, true);
    out.text = localized(s, 'text', `${at}.text`, paragraphs);
    out.try = plain(s, 'try', `${at}.try`, true);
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

  let lesson = null, at = 0, ignoredScene = null;
  // A message event of the page's own origin, dispatched on its own window:
  // unlike postMessage it also reaches a page opened from disk (whose opaque
  // origin no target origin names), and, with no source, it is not answered
  // (the page would answer its own bslip:error replies forever).
  const post = (msg) => window.dispatchEvent(new MessageEvent('message', { data: Object.assign({ version: 1 }, msg), origin: location.origin }));

  // The scene's parameters, theme and panels, through the page's messages.
  function drive() {
    const s = lesson.scenes[at];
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
  }

  // The scene's words in the page's language (again when it changes).
  function render() {
    const s = lesson.scenes[at], n = lesson.scenes.length, lang = pageLang();
    const sec = $('lesson');
    sec.hidden = false;
    sec.dataset.scene = String(at + 1);
    sec.dataset.lang = lang;
    $('lesson-title').textContent = pick(lesson.title, lang);
    $('lesson-count').textContent = t('lesson-count', { scene: at + 1, scenes: n });
    $('lesson-scene').textContent = pick(s.title, lang);
    $('lesson-text').replaceChildren(...pick(s.text, lang).map((p) => Object.assign(document.createElement('p'), { textContent: p })));
    $('lesson-try').textContent = pick(s.tryText, lang) || s.try || '–';
    $('lesson-question').textContent = pick(s.question, lang);
    if (ignoredScene !== null) $('lesson-note').textContent = t('lesson-ignored-scene', { scenes: ignoredScene });
  }

  function show() {
    const s = lesson.scenes[at], n = lesson.scenes.length;
    drive();
    render();
    for (const e of document.querySelectorAll('.lesson-highlight')) e.classList.remove('lesson-highlight');
    const target = s.try && $(s.try);
    if (target) target.classList.add('lesson-highlight');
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
      else ignoredScene = n;
    }
    show();
    // A change of the page's language changes the words only.
    new MutationObserver(() => { if (lesson) render(); }).observe(document.documentElement, { attributes: true, attributeFilter: ['lang'] });
  }

  start().catch((e) => fail(`lesson ${shortName}: ${e.message}`));
})();
