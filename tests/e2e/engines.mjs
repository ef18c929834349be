// The browser engines of the end-to-end tests, behind one small page
// interface: a subset of Playwright's Page (goto, evaluate, waitForFunction,
// click, fill, press, keyboard, mouse, screenshot, setViewportSize, frames)
// plus console errors, so that a test written once runs in each engine.
//
// - chromium: Debian's Chromium through playwright-core (the Page itself).
// - firefox: Firefox ESR through puppeteer-core over WebDriver BiDi.
// - webkit: WebKitGTK's MiniBrowser through selenium-webdriver and
//   WebKitWebDriver (run under Xvfb). It has no BiDi and no log endpoint,
//   and no script before the page's own: the harness puts `consoleHook` (and
//   a page's init scripts) into the HTML it serves or opens from disk.
import { spawn } from 'node:child_process';
import { writeFileSync } from 'node:fs';
import { createServer } from 'node:net';
import puppeteer from 'puppeteer-core';
import selenium from 'selenium-webdriver';

const { Builder, By, Key, Origin } = selenium;

export const ENGINES = ['chromium', 'firefox', 'webkit'];
export const FIREFOX = process.env.FIREFOX || '/usr/bin/firefox-esr';
export const WEBKIT_DRIVER = process.env.WEBKIT_DRIVER || '/usr/bin/WebKitWebDriver';
export const MINIBROWSER = process.env.MINIBROWSER || '/usr/lib/x86_64-linux-gnu/webkit2gtk-4.1/MiniBrowser';

const sleep = (ms) => new Promise((ok) => setTimeout(ok, ms));

/** `p`, or a rejection that names `what` once `ms` have passed without it. */
export function within(p, ms, what) {
  let timer;
  const late = new Promise((_, fail) => {
    timer = setTimeout(() => fail(new Error(`${what} did not finish within ${ms / 1000} s`)), ms);
  });
  return Promise.race([p, late]).finally(() => clearTimeout(timer));
}

/**
 * Runs in a page before its own scripts: collects console.error (unless
 * `options.console` is false), uncaught errors, unhandled rejections, failed
 * loads and dialogs in window.__bslipErrors (with downloadHook beside it).
 * WebKit's driver reports none of them; in Firefox the page's own errors are
 * taken from here (BiDi's log also reports errors of its remote agent, e.g.
 * "Permission denied to access property" while it tracks two cross-origin
 * iframes, which no script of the page sees).
 */
export function consoleHook(options) {
  if (window.__bslipErrors) return;
  const errors = (window.__bslipErrors = []);
  const text = (v) => {
    try {
      return v instanceof Error ? `${v.name}: ${v.message}` : typeof v === 'object' && v !== null ? JSON.stringify(v) : String(v);
    } catch {
      return String(v);
    }
  };
  const error = console.error;
  if (!options || options.console !== false) {
    console.error = function (...a) {
      errors.push(`console error: ${a.map(text).join(' ')}`);
      return error.apply(this, a);
    };
  }
  addEventListener('error', (e) => {
    const t = e.target;
    errors.push(t && t !== window && (t.src || t.href) ? `failed to load ${t.src || t.href}` : `page error: ${e.message}`);
  }, true);
  addEventListener('unhandledrejection', (e) => errors.push(`page error: unhandled rejection: ${text(e.reason)}`));
  for (const name of ['alert', 'confirm', 'prompt']) window[name] = (m) => { errors.push(`unexpected dialog: ${m}`); };
}

/** Keeps the blob of every <a download> click in window.__bslipDownloads (and saves nothing). */
export function downloadHook() {
  if (window.__bslipDownloads) return;
  const blobs = new Map();
  const create = URL.createObjectURL;
  URL.createObjectURL = function (b) {
    const u = create.call(URL, b);
    if (b instanceof Blob) blobs.set(u, b);
    return u;
  };
  window.__bslipDownloads = [];
  const click = HTMLAnchorElement.prototype.click;
  HTMLAnchorElement.prototype.click = function () {
    if (!this.hasAttribute('download')) return click.call(this);
    window.__bslipDownloads.push({ name: this.download, blob: blobs.get(this.href) ?? null, href: this.href });
    return undefined;
  };
}

/** `fn` applied to `arg` as the source of a script. */
export const scriptOf = (fn, arg) => `(${fn.toString()})(${arg === undefined ? '' : JSON.stringify(arg)});`;

/**
 * What every adapter shares: the methods built on `evaluate` (which each
 * engine provides with `click`, `keyboard`, `mouse`, `screenshot`,
 * `setViewportSize`, `frame` and `close`).
 */
class Page {
  constructor(engine) {
    this.engine = engine;
    this._url = 'about:blank';
  }

  url() {
    return this._url;
  }

  async waitForFunction(fn, arg, { timeout = 30000 } = {}) {
    const start = Date.now();
    let last;
    for (;;) {
      try {
        const v = await this.evaluate(fn, arg);
        if (v) return v;
      } catch (e) {
        last = e; // the page is between documents; try again
      }
      if (Date.now() - start > timeout) {
        throw new Error(`waitForFunction: not true within ${timeout} ms: ${fn.toString().slice(0, 160)}${last ? ` (${last.message})` : ''}`);
      }
      await sleep(50);
    }
  }

  waitForTimeout(ms) {
    return sleep(ms);
  }

  inputValue(sel) {
    return this.evaluate((s) => document.querySelector(s).value, sel);
  }

  textContent(sel) {
    return this.evaluate((s) => document.querySelector(s)?.textContent ?? null, sel);
  }

  getAttribute(sel, name) {
    return this.evaluate(([s, n]) => document.querySelector(s).getAttribute(n), [sel, name]);
  }

  isDisabled(sel) {
    return this.evaluate((s) => document.querySelector(s).disabled, sel);
  }

  isHidden(sel) {
    return this.evaluate((s) => {
      const e = document.querySelector(s);
      if (!e) return true;
      const r = e.getBoundingClientRect();
      return r.width === 0 || r.height === 0 || getComputedStyle(e).visibility === 'hidden';
    }, sel);
  }

  async isVisible(sel) {
    return !(await this.isHidden(sel));
  }

  focus(sel) {
    return this.evaluate((s) => document.querySelector(s).focus(), sel);
  }

  /** The element's box in viewport CSS px (as Playwright's boundingBox). */
  boundingBox(sel) {
    return this.evaluate((s) => {
      const r = document.querySelector(s).getBoundingClientRect();
      return { x: r.x, y: r.y, width: r.width, height: r.height };
    }, sel);
  }

  scrollIntoView(sel) {
    return this.evaluate((s) => document.querySelector(s).scrollIntoView({ block: 'center', inline: 'nearest' }), sel);
  }

  /** As Playwright's fill: the value set, then an input event. */
  async fill(sel, value) {
    await this.evaluate(([s, v]) => {
      const e = document.querySelector(s);
      e.focus();
      e.value = v;
      e.dispatchEvent(new Event('input', { bubbles: true }));
    }, [sel, value]);
  }

  async selectOption(sel, value) {
    await this.evaluate(([s, v]) => {
      const e = document.querySelector(s);
      e.value = v;
      e.dispatchEvent(new Event('input', { bubbles: true }));
      e.dispatchEvent(new Event('change', { bubbles: true }));
    }, [sel, value]);
  }

  async press(sel, key) {
    await this.focus(sel);
    await this.keyboard.press(key);
  }

  async type(sel, text) {
    await this.focus(sel);
    for (const ch of text) await this.keyboard.press(ch);
  }
}

// ---------------------------------------------------------------------------
// Firefox: puppeteer-core over WebDriver BiDi.

export async function launchFirefox() {
  const browser = await puppeteer.launch({
    browser: 'firefox',
    executablePath: FIREFOX,
    headless: true,
    protocol: 'webDriverBiDi',
    // The closed network: no update, telemetry or captive-portal checks.
    extraPrefsFirefox: {
      'app.update.enabled': false,
      'network.captive-portal-service.enabled': false,
      'network.connectivity-service.enabled': false,
      'datareporting.policy.dataSubmissionEnabled': false,
      'browser.safebrowsing.malware.enabled': false,
      'browser.safebrowsing.phishing.enabled': false,
      'dom.disable_open_during_load': false,
    },
  });
  return {
    name: 'firefox',
    version: await browser.version(),
    async newPage({ viewport, init = [], onConsoleError, onRequest }) {
      const context = await browser.createBrowserContext();
      const page = await context.newPage();
      await setViewport(page, viewport);
      await page.evaluateOnNewDocument(downloadHook);
      await page.evaluateOnNewDocument(consoleHook, { console: false });
      for (const [fn, arg] of init) await page.evaluateOnNewDocument(fn, arg);
      page.on('console', (m) => { if (m.type() === 'error') onConsoleError(`console error: ${m.text()}`); });
      page.on('dialog', async (d) => {
        onConsoleError(`unexpected dialog: ${d.message()}`);
        await d.dismiss();
      });
      page.on('request', (r) => onRequest(r.url()));
      return new FirefoxPage(page, context);
    },
    close: () => browser.close(),
  };
}

/**
 * The page's viewport, by BiDi's browsingContext.setViewport alone
 * (Puppeteer's setViewport also overrides the screen orientation, a command
 * Firefox ESR 140 does not know).
 */
function setViewport(page, { width, height }) {
  return page.mainFrame().browsingContext.setViewport({ viewport: { width, height } });
}

class FirefoxPage extends Page {
  constructor(page, context) {
    super('firefox');
    this.p = page;
    this.context = context;
    this.keyboard = { press: (key) => page.keyboard.press(key === 'Space' ? ' ' : key) };
    this.mouse = {
      move: (x, y) => page.mouse.move(x, y),
      click: (x, y) => page.mouse.click(x, y),
      wheel: (dx, dy) => page.mouse.wheel({ deltaX: dx, deltaY: dy }),
    };
  }

  async goto(url) {
    this._url = url;
    await this.p.goto(url, { waitUntil: 'load', timeout: 60000 });
  }

  /**
   * The argument travels as JSON and is parsed in the page: BiDi's own
   * deserialisation refuses some plain objects (a key `valueOf` shadows a
   * property of Firefox's Xray wrapper).
   */
  evaluate(fn, arg) {
    if (arg === undefined) return this.p.evaluate(fn);
    return this.p.evaluate((src, json) => new Function(`return (${src})`)()(JSON.parse(json)), fn.toString(), JSON.stringify(arg));
  }

  async click(sel) {
    await this.p.click(sel);
  }

  /** Typed as a user would: the old text selected, the new typed over it. */
  async fill(sel, value) {
    await this.evaluate((s) => {
      const e = document.querySelector(s);
      e.focus();
      e.select();
    }, sel);
    if (value === '') await this.p.keyboard.press('Backspace');
    else await this.p.keyboard.type(value);
  }

  async screenshot({ path, fullPage } = {}) {
    const png = await this.p.screenshot({ fullPage: !!fullPage });
    if (path) writeFileSync(path, png);
    return Buffer.from(png);
  }

  setViewportSize(v) {
    return setViewport(this.p, v);
  }

  /**
   * The page inside the iframe `sel`, found among the page's frames by its
   * URL (an element handle's contentFrame reads the cross-origin window,
   * which Firefox reports as a page error).
   */
  frame(sel) {
    const p = this.p;
    const framePage = new Page('firefox');
    const find = async () => {
      const src = await this.evaluate((s) => document.querySelector(s).src, sel);
      const f = p.frames().find((x) => x.url() === src);
      if (!f) throw new Error(`no frame at ${src}`);
      return f;
    };
    framePage.evaluate = async (fn, arg) => {
      const f = await find();
      if (arg === undefined) return f.evaluate(fn);
      return f.evaluate((src, json) => new Function(`return (${src})`)()(JSON.parse(json)), fn.toString(), JSON.stringify(arg));
    };
    framePage.click = async (s) => (await find()).click(s);
    framePage.keyboard = this.keyboard;
    return framePage;
  }

  /** The uncaught errors consoleHook recorded, in the page and each of its frames. */
  async pageErrors() {
    const errors = [];
    for (const f of this.p.frames()) {
      errors.push(...(await f.evaluate(() => window.__bslipErrors || []).catch(() => [])));
    }
    return errors;
  }

  async close() {
    await this.context.close();
  }
}

// ---------------------------------------------------------------------------
// WebKit: selenium-webdriver against WebKitWebDriver (MiniBrowser).

async function freePort() {
  return new Promise((ok, fail) => {
    const s = createServer();
    s.once('error', fail);
    s.listen(0, '127.0.0.1', () => {
      const { port } = s.address();
      s.close(() => ok(port));
    });
  });
}

/** A WebKitWebDriver process on a free port; resolves to {url, kill}. */
async function startWebKitDriver() {
  const port = await freePort();
  const driver = spawn(WEBKIT_DRIVER, [`--port=${port}`], { stdio: ['ignore', 'ignore', 'pipe'] });
  let stderr = '';
  driver.stderr.on('data', (d) => { stderr = (stderr + d).slice(-2000); });
  const url = `http://127.0.0.1:${port}`;
  for (let i = 0; ; i++) {
    try {
      const r = await fetch(`${url}/status`);
      if (r.ok) break;
    } catch {
      // not listening yet
    }
    if (i > 100) throw new Error(`WebKitWebDriver did not start: ${stderr}`);
    await sleep(100);
  }
  return { url, kill: () => driver.kill() };
}

/**
 * WebKit: each page is a session of its own WebKitWebDriver (one allows a
 * single session at a time, and a test may hold two pages).
 */
export async function launchWebKit() {
  const caps = {
    browserName: 'MiniBrowser',
    'webkitgtk:browserOptions': { binary: MINIBROWSER, args: ['--automation'] },
  };
  let version = '';
  return {
    name: 'webkit',
    get version() {
      return version;
    },
    // A session whose MiniBrowser never comes up leaves WebKitWebDriver
    // waiting with no deadline of its own (seen once, with Firefox's tests
    // running beside): after 60 s it is killed and a new one tried, once.
    async newPage({ viewport }) {
      for (let attempt = 1; ; attempt++) {
        const driver = await startWebKitDriver();
        try {
          const d = await within(new Builder().usingServer(driver.url).withCapabilities(caps).build(), 60000, 'a WebKitWebDriver session (MiniBrowser\'s start)');
          version ||= (await d.getCapabilities()).get('browserVersion') || '';
          await d.manage().setTimeouts({ script: 240000, pageLoad: 60000 });
          const page = new WebKitPage(d, driver);
          await page.setViewportSize(viewport);
          return page;
        } catch (e) {
          driver.kill();
          if (attempt === 2) throw e;
          console.log(`note: ${e.message}; a new WebKitWebDriver is tried once`);
        }
      }
    },
    async close() {},
  };
}

/** Playwright's key names as WebDriver keys. */
const KEYS = {
  Enter: Key.ENTER, Tab: Key.TAB, Escape: Key.ESCAPE, Space: ' ', Backspace: Key.BACK_SPACE,
  ArrowLeft: Key.ARROW_LEFT, ArrowRight: Key.ARROW_RIGHT, ArrowUp: Key.ARROW_UP, ArrowDown: Key.ARROW_DOWN,
  PageUp: Key.PAGE_UP, PageDown: Key.PAGE_DOWN, Home: Key.HOME, End: Key.END,
};

class WebKitPage extends Page {
  constructor(driver, process) {
    super('webkit');
    this.d = driver;
    this.process = process;
    this.keyboard = { press: (key) => driver.actions({ async: true }).sendKeys(KEYS[key] ?? key).perform() };
    const at = (x, y) => ({ x: Math.round(x), y: Math.round(y), origin: Origin.VIEWPORT });
    this.mouse = {
      move: (x, y) => driver.actions({ async: true }).move(at(x, y)).perform(),
      click: (x, y) => driver.actions({ async: true }).move(at(x, y)).click().perform(),
      wheel: (dx, dy) => driver.actions({ async: true }).scroll(0, 0, Math.round(dx), Math.round(dy)).perform(),
    };
  }

  async goto(url) {
    this._url = url;
    await this.d.get(url);
  }

  evaluate(fn, arg) {
    const args = arg === undefined ? [] : [arg];
    return this.d.executeScript(`return (${fn.toString()}).apply(null, arguments);`, ...args);
  }

  async click(sel) {
    await this.scrollIntoView(sel);
    await this.d.findElement(By.css(sel)).click();
  }

  /** Typed as a user would: the old text selected, the new typed over it. */
  async fill(sel, value) {
    await this.evaluate((s) => {
      const e = document.querySelector(s);
      e.focus();
      e.select();
    }, sel);
    await this.d.actions({ async: true }).sendKeys(value === '' ? Key.BACK_SPACE : value).perform();
  }

  async screenshot({ path } = {}) {
    const png = Buffer.from(await this.d.takeScreenshot(), 'base64');
    if (path) writeFileSync(path, png);
    return png;
  }

  /** The viewport (innerWidth × innerHeight) made `width` × `height`: the window around it sized to fit. */
  async setViewportSize({ width, height }) {
    let rect = { width, height };
    for (let i = 0; i < 3; i++) {
      await this.d.manage().window().setRect(rect);
      const inner = await this.evaluate(() => [innerWidth, innerHeight]);
      if (inner[0] === width && inner[1] === height) return;
      const outer = await this.d.manage().window().getRect();
      rect = { width: outer.width + width - inner[0], height: outer.height + height - inner[1] };
    }
  }

  /** The page inside the iframe `sel` (WebDriver switches into it for each call). */
  frame(sel) {
    const d = this.d;
    const framePage = new Page('webkit');
    const inside = async (f) => {
      await d.switchTo().frame(await d.findElement(By.css(sel)));
      try {
        return await f();
      } finally {
        await d.switchTo().defaultContent();
      }
    };
    framePage.evaluate = (fn, arg) => inside(() => this.evaluate(fn, arg));
    framePage.click = (s) => inside(() => d.findElement(By.css(s)).click());
    framePage.keyboard = this.keyboard;
    return framePage;
  }

  /** What consoleHook recorded, in the page and in each of its iframes. */
  async pageErrors() {
    const read = () => this.evaluate(() => window.__bslipErrors || []).catch(() => []);
    const errors = [...(await read())];
    const frames = await this.d.findElements(By.css('iframe')).catch(() => []);
    for (const f of frames) {
      try {
        await this.d.switchTo().frame(f);
        errors.push(...(await read()));
      } catch {
        // a frame that went away
      } finally {
        await this.d.switchTo().defaultContent().catch(() => {});
      }
    }
    return errors;
  }

  async close() {
    await within(this.d.quit(), 30000, 'WebKitWebDriver\'s quit').catch(() => {});
    this.process.kill();
  }
}
