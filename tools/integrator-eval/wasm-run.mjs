// Smoke test and speed of the wasm probes built by wasm-size.sh, in Node:
//   node wasm-run.mjs "$CARGO_TARGET_DIR/integrator-eval-pkg"
// Loads each --target web package with initSync, prints touchdown() at
// example A, and times calls: after a warm-up, batches of 500 calls run
// round-robin over all (probe, opt-level, tol), 5 rounds of 21; the median
// time per call is reported.
import { readFileSync } from "node:fs";
import { pathToFileURL } from "node:url";

const dir = process.argv[2];
const args = [69, 14000, 816, 0.9708346674];
const tols = [1e-8, 1e-10, 1e-12];
const cases = [];
for (const probe of ["ours", "de"]) {
  for (const profile of ["release", "release-o3"]) {
    const pkg = `${dir}/${probe}-${profile}`;
    const m = await import(pathToFileURL(`${pkg}/wasm_${probe}.js`).href);
    m.initSync({ module: readFileSync(`${pkg}/wasm_${probe}_bg.wasm`) });
    const out = Array.from(m.touchdown(...args, 1e-12)).map((v) => v.toPrecision(15));
    cases.push({ probe, profile, m, out, samples: tols.map(() => []) });
  }
}
// Warm-up: let V8 tier every module up to optimised code.
const until = Date.now() + 2000;
while (Date.now() < until) for (const c of cases) for (const tol of tols) c.m.touchdown(...args, tol);
for (let round = 0; round < 5; round++) {
  for (const c of cases) {
    tols.forEach((tol, k) => {
      for (let b = 0; b < 21; b++) {
        const n = 500;
        const t0 = process.hrtime.bigint();
        for (let i = 0; i < n; i++) c.m.touchdown(...args, tol);
        c.samples[k].push(Number(process.hrtime.bigint() - t0) / n / 1e3);
      }
    });
  }
}
console.log("| probe | opt-level | touchdown [t, x, y, vx, vy] at tol 1e-12 | median µs / call (tol 1e-8, 1e-10, 1e-12) |");
console.log("|---|---|---|---|");
for (const c of cases) {
  const med = c.samples.map((s) => {
    s.sort((a, b) => a - b);
    return s[Math.floor(s.length / 2)].toFixed(2);
  });
  const level = c.profile === "release" ? '"s"' : "3";
  console.log(`| wasm-${c.probe} | ${level} | [${c.out.join(", ")}] | ${med.join(", ")} |`);
}
