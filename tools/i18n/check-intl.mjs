// The number and plural table of tests/i18n.rs (tests/i18n/numbers.json),
// checked against the JavaScript engine's own Intl (node's ICU: CLDR), the
// implementation the page uses. The Rust test checks bslip::i18n::Cldr
// against the same table, so the native formatting and Intl agree case by
// case. `node tools/i18n/check-intl.mjs` checks; `--write` writes the
// expected values from Intl (for new cases).
//
// A case: [lang, style, value], style "fixed:D", "signed:D" or "compact"
// (src/i18n/number.rs: Number::fixed, ::signed, ::compact); plural cases
// [lang, "plural-fixed:D", value] give Intl.PluralRules' category.
import { readFileSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const file = join(dirname(fileURLToPath(import.meta.url)), '../../tests/i18n/numbers.json');
const LANGS = ['en', 'de', 'es', 'fr', 'pt-BR', 'zh-Hans'];
const VALUES = [0, -0, 1, -1, 0.5, 1.5, 2, 5, 21, 0.97083, -0.0537607, 1.005, 0.125, 2.675, -0.004, 0.0049,
  999.995, 9.9999, 31.16, 1785, 14000, 1e6, 2e6, 68.123456789, 0.000123456789, 1e308, -1.5e-7, 123456789, 1 / 3, 0.1 + 0.2, NaN, Infinity, -Infinity];
const STYLES = ['fixed:0', 'fixed:1', 'fixed:2', 'fixed:4', 'signed:1', 'signed:4', 'compact'];
const PLURAL_VALUES = [0, 1, 2, 3, 5, 11, 21, 100, 1000000, 2000000, 0.5, 1.5, 1.0, 2.5];
const PLURAL_STYLES = ['plural-fixed:0', 'plural-fixed:1'];

function options(style, value) {
  const [kind, d] = style.replace('plural-', '').split(':');
  const o = { useGrouping: false, signDisplay: kind === 'signed' ? 'exceptZero' : 'negative' };
  if (kind === 'compact') {
    o.maximumSignificantDigits = 6;
    const a = Math.abs(value);
    if (a !== 0 && Number.isFinite(a) && !(a >= 1e-4 && a < 1e6)) o.notation = 'scientific';
  } else {
    o.minimumFractionDigits = +d;
    o.maximumFractionDigits = +d;
  }
  return o;
}

function intl(lang, style, value) {
  if (style.startsWith('plural-')) return new Intl.PluralRules(lang, options(style, value)).select(value);
  let s = new Intl.NumberFormat(lang, options(style, value)).format(value);
  // Sign::ExceptZero writes the typographic minus (number::apply_sign).
  if (style.startsWith('signed') && s.startsWith('-')) s = '−' + s.slice(1);
  return s;
}

// JSON has no NaN or infinities: they travel as strings.
const enc = (v) => (Number.isFinite(v) ? (Object.is(v, -0) ? '-0' : v) : String(v));
const dec = (v) => (typeof v === 'string' ? Number(v) : v);

if (process.argv.includes('--write')) {
  const cases = [];
  for (const lang of LANGS) {
    for (const style of STYLES) for (const v of VALUES) cases.push([lang, style, enc(v), intl(lang, style, v)]);
    for (const style of PLURAL_STYLES) for (const v of PLURAL_VALUES) cases.push([lang, style, enc(v), intl(lang, style, v)]);
  }
  writeFileSync(file, JSON.stringify({ about: 'Expected values from Intl (node ' + process.versions.node + ', ICU ' + process.versions.icu + '); tools/i18n/check-intl.mjs', cases }, null, 0).replace(/\],\[/g, '],\n['));
  console.log(`wrote ${cases.length} cases to ${file}`);
} else {
  const { cases } = JSON.parse(readFileSync(file, 'utf8'));
  let bad = 0;
  for (const [lang, style, v, want] of cases) {
    const got = intl(lang, style, dec(v));
    if (got !== want) {
      bad++;
      console.log(`${lang} ${style} ${v}: Intl gives ${JSON.stringify(got)}, the table ${JSON.stringify(want)}`);
    }
  }
  console.log(`${cases.length - bad} passed, ${bad} failed`);
  process.exit(bad ? 1 : 0);
}
