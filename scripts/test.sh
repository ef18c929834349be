#!/usr/bin/env bash
# Runs every test of bslip, installing what they need first:
# formatting and lints, native tests (model, CLI), wasm-bindgen tests in
# Chromium, Firefox and WebKit, the real Trunk release build, and the
# end-to-end tests of the built page: all of them in headless Chromium, their
# cross-engine share in Firefox ESR and WebKitGTK's MiniBrowser (under Xvfb).
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PWD/tests/e2e/node_modules/.bin:$PATH"
scripts/setup.sh all

step() { printf '\n== %s\n' "$*"; }

step "format and lints"
cargo fmt --all --check
cargo clippy --workspace --all-targets -- -D warnings
cargo clippy --workspace --target wasm32-unknown-unknown --all-targets -- -D warnings
RUSTDOCFLAGS="-D warnings" cargo doc --no-deps
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps --target wasm32-unknown-unknown

step "native tests (model, CLI)"
cargo test --workspace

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
trunk build --release --public-url ./
cargo build --release --bin bslip

step "end-to-end tests in headless Chromium"
node tests/e2e/run.mjs
step "end-to-end tests in headless Firefox (the cross-engine share)"
node tests/e2e/run.mjs --engine firefox --skip speed:
step "end-to-end tests in WebKit (the cross-engine share; MiniBrowser under Xvfb)"
xvfb-run -a -s "-screen 0 1920x1280x24" node tests/e2e/run.mjs --engine webkit --skip speed:
