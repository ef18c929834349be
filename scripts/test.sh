#!/usr/bin/env bash
# Runs every test of bslip, installing what they need first:
# formatting and lints, native tests (model, CLI), wasm-bindgen tests in
# Chromium, Firefox and WebKit, the real Trunk release build, and the
# end-to-end tests of the built page: all of them in headless Chromium, their
# cross-engine share in Firefox ESR and WebKitGTK's MiniBrowser (under Xvfb).
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PWD/tests/e2e/node_modules/.bin:$PATH"
# Each step's start is stamped with the minutes and seconds since this
# script began (a full run from a cold machine is kept under 30 minutes:
# docs/performance.md, "The test run's time").
start=$SECONDS
stamp() { printf '%d:%02d' $(((SECONDS - start) / 60)) $(((SECONDS - start) % 60)); }
step() { printf '\n== [%s] %s\n' "$(stamp)" "$*"; }

# Some steps run beside others (`beside`), each in its own process group,
# its output kept in a file and shown when it is joined (`joined`): on two
# cores each cargo build and install leaves part of them idle (its last
# crates, its link, the one codegen unit of a release build), and the
# browsers' tests mostly wait. A failing step stops the run, and the steps
# still running beside it are stopped.
besides=()
beside() {
  local name="$1"
  shift
  local log
  log="$(mktemp "${TMPDIR:-/tmp}/bslip-$name-XXXXXX")"
  setsid "$@" >"$log" 2>&1 &
  besides+=("$name:$!:$log")
}
stop_besides() {
  local entry pid
  for entry in "${besides[@]}"; do
    pid="$(cut -d: -f2 <<<"$entry")"
    kill -- "-$pid" 2>/dev/null || true
  done
}
trap stop_besides EXIT
joined() {
  local name="$1" entry pid log rc=0 rest=()
  for entry in "${besides[@]}"; do
    if [ "${entry%%:*}" = "$name" ]; then
      pid="$(cut -d: -f2 <<<"$entry")"
      log="$(cut -d: -f3- <<<"$entry")"
    else
      rest+=("$entry")
    fi
  done
  besides=("${rest[@]}")
  wait "$pid" || rc=$?
  cat "$log"
  rm -f "$log"
  [ "$rc" = 0 ] || { echo "$name failed (exit $rc)" >&2; exit "$rc"; }
}

# The set-up beside the lints and the native tests, which need only the
# wasm target.
step "set-up (scripts/setup.sh all, beside the lints and the native tests)"
scripts/setup.sh target
beside setup scripts/setup.sh all

step "format and lints"
cargo fmt --all --check
cargo clippy --workspace --all-targets -- -D warnings
cargo clippy --workspace --target wasm32-unknown-unknown --all-targets -- -D warnings
RUSTDOCFLAGS="-D warnings" cargo doc --no-deps
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps --target wasm32-unknown-unknown

step "native tests (model, CLI)"
cargo test --workspace

step "set-up done"
joined setup

# The CLI and the page's release builds beside the wasm-bindgen tests.
step "release builds of the CLI and the page, beside the wasm-bindgen tests"
beside cli cargo build --release --bin bslip
beside page trunk build --release --public-url ./

# WebKitGTK under Xvfb draws slowly with its DMA-BUF renderer (100-380 ms a
# frame instead of 23-31 ms): the test environment, not the page.
export WEBKIT_DISABLE_DMABUF_RENDERER=1
wasm_tests=(cargo test --target wasm32-unknown-unknown -p bslip-web --test web)
export CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER=wasm-bindgen-test-runner
step "wasm-bindgen tests in headless Chromium"
CHROMEDRIVER=/usr/bin/chromedriver "${wasm_tests[@]}"
step "wasm-bindgen tests in headless Firefox"
GECKODRIVER="$(command -v geckodriver)" WASM_BINDGEN_TEST_WEBDRIVER_JSON=tests/browser/firefox.json "${wasm_tests[@]}"
step "wasm-bindgen tests in WebKit (MiniBrowser under Xvfb)"
SAFARIDRIVER=/usr/bin/WebKitWebDriver xvfb-run -a -s "-screen 0 1920x1280x24" "${wasm_tests[@]}"

step "release build of the page (trunk build --release --public-url ./)"
joined page
step "release build of the CLI (cargo build --release --bin bslip)"
joined cli

step "end-to-end tests in headless Chromium"
node tests/e2e/run.mjs
step "end-to-end tests in headless Firefox (the cross-engine share)"
node tests/e2e/run.mjs --engine firefox --skip speed:
step "end-to-end tests in WebKit (the cross-engine share; MiniBrowser under Xvfb)"
xvfb-run -a -s "-screen 0 1920x1280x24" node tests/e2e/run.mjs --engine webkit --skip speed:
step "all passed"
