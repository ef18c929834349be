// End-to-end tests of a lesson's languages (issue 21): the paper's lesson
// in the page's language (<html lang>, which the page sets), a change of
// language that changes the words and nothing else, the fallbacks (same
// language in another region, English, the first), a lecturer's lesson in
// one language only, the lesson box's own words from the page's catalogue
// (window.bslipText) or in English, and a bad language key named.
import { mkdtempSync, readdirSync, readFileSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { assert, open, test, errors, openPages, browser, DIST, ROOT, inLanguage } from './harness.mjs';
import { serve } from './serve.mjs';

const RAW = JSON.parse(readFileSync(join(ROOT, 'www/lessons/paper.json'), 'utf8'));
const LANGS = ['en', 'de', 'es', 'fr', 'pt-BR', 'zh-Hans'];

// A count of the lesson's messages to the page (the page's language is
// lang=, which the page puts in <html lang> before the lesson starts).
const setLang = () => {
  window.bslipTestPosts = 0;
  window.addEventListener('message', (e) => { if (e.data && /^bslip:(preset|set|panels|theme|play|pause)$/.test(e.data.type)) window.bslipTestPosts++; });
};

const shown = (page) => page.evaluate(() => ({
  scene: document.getElementById('lesson').dataset.scene,
  lang: document.getElementById('lesson').dataset.lang,
  error: document.getElementById('lesson').dataset.error,
  head: document.getElementById('lesson-title').textContent,
  count: document.getElementById('lesson-count').textContent,
  title: document.getElementById('lesson-scene').textContent,
  text: [...document.querySelectorAll('#lesson-text p')].map((p) => p.textContent),
  tryText: document.getElementById('lesson-try').textContent,
  question: document.getElementById('lesson-question').textContent,
  alpha: document.getElementById('alpha-num').value,
  posts: window.bslipTestPosts,
}));

function expectIn(s, lang, n, what) {
  const want = inLanguage(RAW, lang), sc = want.scenes[n - 1];
  assert(s.scene === `${n}` && s.title === sc.title && s.head === want.title, `${what}: scene ${s.scene} "${s.title}" / "${s.head}" (error ${s.error})`);
  assert(JSON.stringify(s.text) === JSON.stringify(sc.text), `${what}: text ${JSON.stringify(s.text)}`);
  assert(s.question === sc.question && s.tryText === sc.try_text, `${what}: question/try ${s.question} / ${s.tryText}`);
}

test('lesson languages: lesson=paper in each of the six languages; a change of <html lang> changes the words only', async () => {
  // The paper's lesson carries all six, each its own text.
  const titles = new Set(LANGS.map((l) => inLanguage(RAW, l).scenes[3].question));
  assert(titles.size === 6, `six different questions: ${[...titles]}`);
  for (const lang of LANGS) {
    const page = await open(`?lesson=paper&scene=4&lang=${lang}`, { init: setLang });
    await page.waitForFunction((l) => document.getElementById('lesson').dataset.lang === l, lang, { timeout: 15000 });
    expectIn(await shown(page), lang, 4, `lang ${lang}`);
    await page._close();
  }
  // At run time: German → French, the same scene, no message to the page
  // (the run, the parameters and the panels stay).
  const page = await open('?lesson=paper&scene=2&lang=de', { init: setLang });
  await page.waitForFunction(() => document.getElementById('lesson').dataset.lang === 'de' && document.getElementById('alpha-num').value === '69.00', null, { timeout: 15000 });
  const before = await shown(page);
  expectIn(before, 'de', 2, 'de before the switch');
  const t0 = +(await page.getAttribute('#stage', 'data-time'));
  await page.selectOption('#lang', 'fr');
  await page.waitForFunction(() => document.getElementById('lesson').dataset.lang === 'fr');
  const after = await shown(page);
  expectIn(after, 'fr', 2, 'fr after the switch');
  assert(after.posts === before.posts && after.alpha === before.alpha, `the switch sent ${after.posts - before.posts} messages to the page`);
  await page.waitForTimeout(300);
  const t1 = +(await page.getAttribute('#stage', 'data-time'));
  assert(t1 >= t0, `the run went on: t ${t0} → ${t1}`);
  await page._close();
});

test('lesson languages: the fallbacks, a lesson in one language, the box\'s words from the page, a bad key', async () => {
  // lang=pt → pt-BR, zh-CN → zh-Hans (the page's languages), ja → English.
  for (const [lang, as] of [['pt', 'pt-BR'], ['zh-CN', 'zh-Hans'], ['ja', 'en'], ['de-AT', 'de']]) {
    const page = await open(`?lesson=paper&scene=1&lang=${lang}`, { init: setLang });
    await page.waitForFunction((l) => document.getElementById('lesson').dataset.lang === l, as, { timeout: 15000 });
    expectIn(await shown(page), as, 1, `lang ${lang} as ${as}`);
    await page._close();
  }
  // A lecturer's lessons beside the page: one in German only (plain
  // strings), one in German and French only, one with a bad language key.
  const dir = mkdtempSync(join(tmpdir(), 'bslip-lessons-lang-'));
  for (const f of readdirSync(DIST)) symlinkSync(join(DIST, f), join(dir, f));
  const one = { lesson: 1, title: 'Meine Lektion', scenes: [{ title: 'Eins', set: 'alpha=71&k=15000', text: ['Erster Satz.'], question: 'Warum?', try: 'alpha', try_text: 'α0' }] };
  const two = { lesson: 1, title: { de: 'Zwei', fr: 'Deux' }, scenes: [{ title: { de: 'Eins', fr: 'Un' }, text: { de: ['Erster Satz.', 'Zweiter.'], fr: ['Première phrase.'] }, question: { de: 'Warum?', fr: 'Pourquoi ?' } }] };
  const bad = { lesson: 1, title: 'x', scenes: [{ title: { de: 'Eins', 'not a tag': 'x' }, text: ['a'], question: 'b' }] };
  const badText = { lesson: 1, title: 'x', scenes: [{ title: 'a', text: { de: 'not a list' }, question: 'b' }] };
  writeFileSync(join(dir, 'one.json'), JSON.stringify(one));
  writeFileSync(join(dir, 'two.json'), JSON.stringify(two));
  writeFileSync(join(dir, 'bad.json'), JSON.stringify(bad));
  writeFileSync(join(dir, 'badtext.json'), JSON.stringify(badText));
  const srv = await serve(dir);
  const at = async (q, lang) => {
    const context = await browser.newContext({ viewport: { width: 1400, height: 1000 } });
    await context.addInitScript(setLang);
    const page = await context.newPage();
    page.on('pageerror', (e) => errors.push(`page error: ${e.message}`));
    await page.goto(`${srv.url}${q}&lang=${lang}`);
    openPages.push(page);
    page._close = async () => { openPages.splice(openPages.indexOf(page), 1); await context.close(); };
    await page.waitForFunction(() => document.getElementById('lesson').dataset.scene || document.getElementById('lesson').dataset.error, null, { timeout: 15000 });
    return page;
  };
  // One language: shown as it is on an English page; the box's words in English.
  let page = await at('?lesson=one.json', 'en');
  let s = await shown(page);
  assert(s.title === 'Eins' && s.head === 'Meine Lektion' && s.text[0] === 'Erster Satz.' && s.question === 'Warum?', `one language: ${JSON.stringify(s)}`);
  assert(s.count === 'scene 1 of 1', `the box's words in English without the page's catalogue: ${s.count}`);
  await page._close();
  // German and French only: French for fr, the first (German) for es; the
  // box's words from the page's catalogue when it offers them.
  page = await at('?lesson=two.json', 'fr');
  s = await shown(page);
  assert(s.title === 'Un' && s.head === 'Deux' && JSON.stringify(s.text) === '["Première phrase."]' && s.question === 'Pourquoi ?', `fr: ${JSON.stringify(s)}`);
  await page._close();
  page = await at('?lesson=two.json', 'es');
  s = await shown(page);
  assert(s.title === 'Eins' && s.text.length === 2 && s.question === 'Warum?', `es without es or en: the first language: ${JSON.stringify(s)}`);
  assert(s.count === 'escena 1 de 1', `the box's words from the page's catalogue (window.bslipText): ${s.count}`);
  await page._close();
  page = await at('?lesson=bad.json', 'en');
  s = await shown(page);
  assert(/scenes\[0\]\.title: "not a tag" is not a language tag/.test(s.error || ''), `bad key: ${s.error}`);
  await page._close();
  page = await at('?lesson=badtext.json', 'en');
  s = await shown(page);
  assert(/scenes\[0\]\.text\.de: expected a list of 1 to 6 paragraphs/.test(s.error || ''), `bad text: ${s.error}`);
  await page._close();
  await srv.close();
});
