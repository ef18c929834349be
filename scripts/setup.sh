#!/usr/bin/env bash
# Installs what building and testing bslip need, skipping what is present.
#   scripts/setup.sh          everything (also the browsers, their drivers and the node packages)
#   scripts/setup.sh serve    only what `trunk serve` needs
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/versions.env
want="${1:-all}"
export PATH="$HOME/.cargo/bin:$PATH"

say() { printf '[setup] %s\n' "$*"; }

# The wasm target.
if ! rustup target list --installed | grep -qx wasm32-unknown-unknown; then
  say "adding the wasm32-unknown-unknown target"
  rustup target add wasm32-unknown-unknown
fi

# Trunk, at the pinned version. Built unoptimised (--debug): it only drives
# cargo and wasm-bindgen, and this builds in about 3 minutes instead of 10.
if ! trunk --version 2>/dev/null | grep -q " ${TRUNK_VERSION}\$"; then
  say "installing trunk ${TRUNK_VERSION}"
  cargo install --debug --locked trunk --version "${TRUNK_VERSION}"
fi

# wasm-bindgen-cli, at exactly Cargo.lock's wasm-bindgen version.
[ -f Cargo.lock ] || cargo generate-lockfile
WBG=$(awk '/^name = "wasm-bindgen"$/{getline; gsub(/[^0-9.]/,""); print; exit}' Cargo.lock)
if ! wasm-bindgen --version 2>/dev/null | grep -q " ${WBG}\$"; then
  say "installing wasm-bindgen-cli ${WBG}"
  cargo install --debug wasm-bindgen-cli --version "${WBG}"
fi

[ "$want" = serve ] && exit 0

# The three browser engines of the tests, from Debian: Chromium and
# ChromeDriver, Firefox ESR, WebKitGTK's WebDriver (it launches MiniBrowser),
# Xvfb (MiniBrowser has no headless mode) and the Liberation fonts (the
# canvases' font stack, src/plot/mod.rs `FONT`, on Linux).
need=()
command -v chromium >/dev/null || need+=(chromium)
command -v chromedriver >/dev/null || need+=(chromium-driver)
command -v firefox-esr >/dev/null || need+=(firefox-esr)
[ -x /usr/bin/WebKitWebDriver ] || need+=(webkit2gtk-driver)
command -v xvfb-run >/dev/null || need+=(xvfb)
[ -d /usr/share/fonts/truetype/liberation ] || need+=(fonts-liberation)
if [ ${#need[@]} -gt 0 ]; then
  say "installing ${need[*]}"
  SUDO=""; [ "$(id -u)" = 0 ] || SUDO=sudo
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get install -y "${need[@]}" >/dev/null 2>&1 || {
    $SUDO apt-get update >/dev/null
    $SUDO apt-get install -y "${need[@]}" >/dev/null
  }
fi

# geckodriver (Firefox's WebDriver) is not a Debian package: from crates.io,
# at the pinned version, as a debug build like trunk's and wasm-bindgen's
# (it only relays WebDriver commands; on a cold machine the debug build
# takes 1 min 45 s against 2 min 50 s for the release build).
# (Its version read whole first: it prints several lines, and `grep -q`
# closing the pipe early makes it panic, which pipefail would count.)
gecko="$(geckodriver --version 2>/dev/null || true)"
if ! grep -q "^geckodriver ${GECKODRIVER_VERSION}\b" <<<"$gecko"; then
  say "installing geckodriver ${GECKODRIVER_VERSION}"
  cargo install --debug --locked geckodriver --version "${GECKODRIVER_VERSION}"
fi

# Node packages of the end-to-end tests (playwright-core for Chromium,
# puppeteer-core for Firefox, selenium-webdriver for WebKit; binaryen's wasm-opt).
if [ -f tests/e2e/package.json ]; then
  if [ ! -d tests/e2e/node_modules ] || [ tests/e2e/package-lock.json -nt tests/e2e/node_modules ]; then
    say "installing node packages for tests/e2e"
    (cd tests/e2e && npm ci --no-audit --no-fund --loglevel=error)
  fi
fi
