#!/usr/bin/env bash
# Runs every test of bslip, installing what they need first:
# formatting and lints, native tests (model, CLI), wasm-bindgen tests in
# headless Chromium, the real Trunk release build, and the end-to-end tests
# of the built page in headless Chromium.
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

step "wasm-bindgen tests in headless Chromium"
CHROMEDRIVER=/usr/bin/chromedriver \
CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER=wasm-bindgen-test-runner \
  cargo test --target wasm32-unknown-unknown -p bslip-web --test web

step "release build of the page (trunk build --release --public-url ./)"
trunk build --release --public-url ./
cargo build --release --bin bslip

step "end-to-end tests in headless Chromium"
node tests/e2e/run.mjs
