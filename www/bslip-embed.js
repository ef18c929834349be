// <bslip-lab>: bslip in a course page (docs/embedding.md). Include once:
//   <script src="https://example.org/bslip/bslip-embed.js"></script>
//   <bslip-lab alpha="69" k="14000" energy="816" panels="stage,plots" autoplay height="auto"></bslip-lab>
// The element creates the iframe, talks to it with the bslip: message API
// (window.postMessage, version 1), follows its height (height="auto"),
// turns attribute changes into bslip:set and re-dispatches bslip's
// messages as DOM events (bslip-ready, bslip-state, bslip-fixed-point,
// bslip-apex, bslip-gait, bslip-resize, bslip-error, bslip-escape).
// No dependencies; nothing received is inserted as HTML.
(function () {
  'use strict';
  if (!window.customElements || customElements.get('bslip-lab')) return;
  const script = document.currentScript;
  const BASE = script && script.src ? new URL('./', script.src).href : new URL('./', location.href).href;
  const PARAMS = ['alpha', 'k', 'energy', 'gait', 'start', 'y', 'speed', 'lang'];
  const TIMEOUT_MS = 10000;
  const labs = new Set();

  // One listener for every element: a message belongs to the element whose
  // iframe sent it (event.source), so several elements never mix.
  window.addEventListener('message', function (e) {
    const d = e.data;
    if (!d || typeof d !== 'object' || typeof d.type !== 'string' || d.type.indexOf('bslip:') !== 0) return;
    for (const lab of labs) {
      if (lab._frame && e.source === lab._frame.contentWindow && (lab._origin === '*' || e.origin === lab._origin)) {
        lab._receive(d);
      }
    }
  });

  class BslipLab extends HTMLElement {
    static get observedAttributes() {
      return PARAMS.concat(['panels', 'theme', 'preset', 'src', 'height', 'autoplay', 'origin', 'lesson', 'scene']);
    }

    connectedCallback() {
      labs.add(this);
      if (!this.hasAttribute('tabindex')) this.setAttribute('tabindex', '-1'); // Esc in the lab focuses the element
      if (!this.style.display) this.style.display = 'block';
      if (!this._frame) this._build();
    }

    disconnectedCallback() {
      labs.delete(this);
    }

    // The iframe's URL: the attributes as bslip's URL parameters.
    _url() {
      const u = new URL(this.getAttribute('src') || BASE, location.href);
      const q = u.searchParams;
      for (const a of ['preset'].concat(PARAMS, ['panels', 'theme', 'lesson', 'scene'])) {
        if (this.hasAttribute(a)) q.set(a, this.getAttribute(a));
      }
      q.set('embed', '1');
      if (this.hasAttribute('autoplay')) q.set('autoplay', this.getAttribute('autoplay') === '0' ? '0' : '1');
      // Only this page may drive the lab (unless origin="…" says otherwise).
      const origin = this.getAttribute('origin') || (location.origin !== 'null' ? location.origin : '');
      if (origin) q.set('origin', origin);
      return u;
    }

    _build() {
      const u = this._url();
      this._origin = u.protocol === 'file:' || u.origin === 'null' ? '*' : u.origin;
      this._ready = false;
      this._queue = [];
      this._pending = new Map();
      this._ids = 0;
      const f = document.createElement('iframe');
      f.title = this.getAttribute('title') || 'bslip: bipedal spring-mass model';
      f.setAttribute('allowfullscreen', '');
      f.setAttribute('allow', 'fullscreen');
      f.setAttribute('loading', 'lazy');
      f.style.cssText = 'display:block;width:100%;border:0;';
      f.src = u.href;
      if (this._frame) this._frame.remove();
      this._frame = f;
      this._height();
      this.appendChild(f);
    }

    _height() {
      const h = this.getAttribute('height');
      if (h === 'auto') {
        if (!this._frame.style.height) this._frame.style.height = '600px';
      } else {
        this._frame.style.height = h && /^\d+(\.\d+)?$/.test(h) ? h + 'px' : h || '600px';
      }
    }

    attributeChangedCallback(name, old, value) {
      if (!this._frame || old === value) return;
      if (name === 'src' || name === 'origin' || name === 'lesson' || name === 'scene') return this._build();
      if (name === 'height') return this._height();
      if (PARAMS.includes(name) && value !== null) return this.set({ [name]: value });
      if (name === 'panels' && value) return this._post({ type: 'bslip:panels', list: value });
      if (name === 'theme' && value) return this._post({ type: 'bslip:theme', name: value });
      if (name === 'preset' && value) return this._post({ type: 'bslip:preset', name: value });
      if (name === 'autoplay') return this._post({ type: value === null || value === '0' ? 'bslip:pause' : 'bslip:play' });
    }

    // Sends now, or when the lab says bslip:ready.
    _post(msg) {
      msg.version = 1;
      if (!this._ready) this._queue.push(msg);
      else this._frame.contentWindow.postMessage(msg, this._origin);
    }

    _receive(d) {
      const kind = d.type.slice('bslip:'.length);
      if (kind === 'ready') {
        this._ready = true;
        const q = this._queue;
        this._queue = [];
        for (const m of q) this._post(m);
      } else if (kind === 'resize' && this.getAttribute('height') === 'auto' && typeof d.height === 'number' && d.height > 0) {
        this._frame.style.height = Math.ceil(d.height) + 'px';
      } else if (kind === 'escape') {
        this.focus();
      }
      if (d.id !== undefined && this._pending.has(d.id)) {
        const p = this._pending.get(d.id);
        this._pending.delete(d.id);
        clearTimeout(p.timer);
        if (kind === 'error') p.reject(new Error(String(d.message)));
        else p.resolve(d);
      }
      this.dispatchEvent(new CustomEvent('bslip-' + kind, { detail: d }));
    }

    // A request answered by the reply with its id.
    _ask(msg) {
      const id = 'bslip-lab-' + ++this._ids;
      msg.id = id;
      return new Promise((resolve, reject) => {
        const timer = setTimeout(() => {
          this._pending.delete(id);
          reject(new Error('bslip did not answer ' + msg.type));
        }, TIMEOUT_MS);
        this._pending.set(id, { resolve, reject, timer });
        this._post(msg);
      });
    }

    play() { this._post({ type: 'bslip:play' }); }
    pause() { this._post({ type: 'bslip:pause' }); }
    reset() { this._post({ type: 'bslip:reset' }); }
    step(until) { this._post({ type: 'bslip:step', until: until === 'apex' ? 'apex' : 'event' }); }
    push(height) { this._post({ type: 'bslip:push', height }); }
    preset(name) { this._post({ type: 'bslip:preset', name }); }
    panels(list) { this._post({ type: 'bslip:panels', list }); }
    theme(name) { this._post({ type: 'bslip:theme', name }); }
    set(params) { this._post({ type: 'bslip:set', params }); }
    /** A promise of the lab's state (the bslip:state message). */
    state() { return this._ask({ type: 'bslip:get' }); }
    /** The lab's iframe. */
    get iframe() { return this._frame; }
  }

  customElements.define('bslip-lab', BslipLab);
})();
