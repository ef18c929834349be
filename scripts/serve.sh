#!/usr/bin/env bash
# Installs what is missing (wasm target, Trunk, wasm-bindgen-cli) and serves
# the app at http://127.0.0.1:8080 (rebuilding on change).
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"
scripts/setup.sh serve
exec trunk serve "$@"
