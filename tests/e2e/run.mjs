// End-to-end tests of the built page (dist/, `trunk build --release --public-url ./`)
// in Debian's headless Chromium, driven by playwright-core, served on loopback.
// Compares what the page shows with the real `bslip` CLI. Screenshots go to
// artifacts/e2e/. Prints the measured frame time, first-frame time and sizes.
// Every `*.test.mjs` beside this file registers its tests with the harness.
//
//   node tests/e2e/run.mjs [--engine chromium|firefox|webkit] [--skip name]... [filter]
//
// Chromium runs every test; Firefox and WebKit the cross-engine share
// (tests registered with `{ engines: ALL }`). WebKit needs a display:
// `xvfb-run -a node tests/e2e/run.mjs --engine webkit`. `--skip` leaves out
// the tests whose name contains it (scripts/test.sh: the speed test outside
// Chromium, which measures and asserts little, for the run's time).
import { readdirSync } from 'node:fs';
import { dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { runAll } from './harness.mjs';

const here = dirname(fileURLToPath(import.meta.url));
for (const f of readdirSync(here).filter((f) => f.endsWith('.test.mjs')).sort()) {
  await import(`./${f}`);
}
const args = process.argv.slice(2);
const skip = [];
for (const flag of ['--engine', '--skip']) {
  for (let at = args.indexOf(flag); at >= 0; at = args.indexOf(flag)) {
    if (flag === '--skip') skip.push(args[at + 1]);
    args.splice(at, 2);
  }
}
process.exit(await runAll(args[0], skip));
