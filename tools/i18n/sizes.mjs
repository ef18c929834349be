// Each language's message file, gzipped at level 9 as the page's transfer
// test measures (tests/e2e/page.test.mjs): issue 21's bar is 12 kB
// (12,000 bytes) for each language beyond English, which the page fetches
// only when it is chosen. `node tools/i18n/sizes.mjs` prints them and
// fails above the bar.
import { readdirSync, readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';

const dir = join(dirname(fileURLToPath(import.meta.url)), '../../www/locales');
let bad = 0;
for (const f of readdirSync(dir).filter((f) => f.endsWith('.ftl')).sort()) {
  const raw = readFileSync(join(dir, f));
  const gz = gzipSync(raw, { level: 9 }).length;
  const over = f !== 'en.ftl' && gz > 12000;
  if (over) bad++;
  console.log(`${f}: ${raw.length} bytes, ${gz} bytes gzip${over ? '  OVER 12,000' : ''}`);
}
process.exit(bad ? 1 : 0);
