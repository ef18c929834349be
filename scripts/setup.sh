#!/usr/bin/env bash
# Installs what building and testing bslip need, skipping what is present.
#   scripts/setup.sh          everything (also the browsers, their drivers and the node packages)
#   scripts/setup.sh serve    only what `trunk serve` needs
#   scripts/setup.sh target   only the wasm32 target (what `cargo clippy --target wasm32-…` needs)
#
# The installs that are missing run side by side, each logging to a file that
# is printed if it fails: Debian's packages and the node packages mostly wait
# on the network and on disk while the cargo installs compile, and each cargo
# install leaves part of the two cores idle (its last crates and its link run
# alone). On a fresh machine this is most of a test run's set-up.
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
[ "$want" = target ] && exit 0

logs="$(mktemp -d "${TMPDIR:-/tmp}/bslip-setup-XXXXXX")"
jobs_started=()
# `started NAME CMD…`: runs CMD in the background, its output in a file of
# $logs named after NAME (with every character but letters, digits, '.' and
# '-' made '_': NAME may hold a path, "node packages for tests/e2e").
logfile() { printf '%s/%s.log' "$logs" "${1//[^A-Za-z0-9.-]/_}"; }
started() {
  local name="$1"
  shift
  say "installing ${name}"
  ("$@") >"$(logfile "$name")" 2>&1 &
  jobs_started+=("$name:$!")
}
# Waits for every job started; prints the log of each that failed.
wait_all() {
  local failed=0 entry name pid
  for entry in "${jobs_started[@]}"; do
    name="${entry%%:*}"
    pid="${entry##*:}"
    if wait "$pid"; then
      say "installed ${name}"
    else
      say "installing ${name} failed; its log:"
      cat "$(logfile "$name")" >&2
      failed=1
    fi
  done
  jobs_started=()
  return "$failed"
}

# Debian's packages, first: they take longest to start and need no CPU to
# speak of. The three browser engines of the tests: Chromium and
# ChromeDriver, Firefox ESR, WebKitGTK's WebDriver (it launches MiniBrowser),
# Xvfb (MiniBrowser has no headless mode) and the Liberation fonts (the
# canvases' font stack, src/plot/mod.rs `FONT`, on Linux).
apt_install() {
  local SUDO=""
  [ "$(id -u)" = 0 ] || SUDO=sudo
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get install -y "$@" || {
    $SUDO apt-get update
    $SUDO apt-get install -y "$@"
  }
}
if [ "$want" = all ]; then
  need=()
  command -v chromium >/dev/null || need+=(chromium)
  command -v chromedriver >/dev/null || need+=(chromium-driver)
  command -v firefox-esr >/dev/null || need+=(firefox-esr)
  [ -x /usr/bin/WebKitWebDriver ] || need+=(webkit2gtk-driver)
  command -v xvfb-run >/dev/null || need+=(xvfb)
  [ -d /usr/share/fonts/truetype/liberation ] || need+=(fonts-liberation)
  [ ${#need[@]} -eq 0 ] || started "Debian packages (${need[*]})" apt_install "${need[@]}"

  # Node packages of the end-to-end tests (playwright-core for Chromium,
  # puppeteer-core for Firefox, selenium-webdriver for WebKit; binaryen's wasm-opt).
  if [ -f tests/e2e/package.json ]; then
    if [ ! -d tests/e2e/node_modules ] || [ tests/e2e/package-lock.json -nt tests/e2e/node_modules ]; then
      started "node packages for tests/e2e" bash -c 'cd tests/e2e && npm ci --no-audit --no-fund --loglevel=error'
    fi
  fi
fi

# The tools below are built unoptimised (--debug) and without debug info:
# they only drive cargo, wasm-bindgen and the browsers. Debug info made
# trunk's build 2.4 times as long (docs/performance.md, "The test run's time").
export CARGO_PROFILE_DEV_DEBUG=0

# Trunk, at the pinned version.
if ! trunk --version 2>/dev/null | grep -q " ${TRUNK_VERSION}\$"; then
  started "trunk ${TRUNK_VERSION}" cargo install --debug --locked trunk --version "${TRUNK_VERSION}"
fi

# wasm-bindgen-cli, at exactly Cargo.lock's wasm-bindgen version.
[ -f Cargo.lock ] || cargo generate-lockfile
WBG=$(awk '/^name = "wasm-bindgen"$/{getline; gsub(/[^0-9.]/,""); print; exit}' Cargo.lock)
if ! wasm-bindgen --version 2>/dev/null | grep -q " ${WBG}\$"; then
  started "wasm-bindgen-cli ${WBG}" cargo install --debug wasm-bindgen-cli --version "${WBG}"
fi

# geckodriver (Firefox's WebDriver) is not a Debian package: from crates.io,
# at the pinned version, built like trunk and wasm-bindgen (it only relays
# WebDriver commands).
# (Its version read whole first: it prints several lines, and `grep -q`
# closing the pipe early makes it panic, which pipefail would count.)
if [ "$want" = all ]; then
  gecko="$(geckodriver --version 2>/dev/null || true)"
  if ! grep -q "^geckodriver ${GECKODRIVER_VERSION}\b" <<<"$gecko"; then
    started "geckodriver ${GECKODRIVER_VERSION}" cargo install --debug --locked geckodriver --version "${GECKODRIVER_VERSION}"
  fi
fi

if [ ${#jobs_started[@]} -gt 0 ]; then
  wait_all || {
    say "set-up failed (logs in $logs)"
    exit 1
  }
fi
rm -rf "$logs"
