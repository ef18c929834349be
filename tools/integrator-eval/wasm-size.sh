#!/bin/sh
# wasm size of the three probes (issue #2): builds each for wasm32-unknown-unknown
# with opt-level "s" (profile release) and 3 (profile release-o3), both with
# LTO and one codegen unit, runs `wasm-bindgen --target web` (0.2.130) and
# prints the raw and `gzip -9` sizes of the resulting _bg.wasm.
#
# Build output goes to $CARGO_TARGET_DIR (default: outside the repository).
set -eu
cd "$(dirname "$0")"
: "${CARGO_TARGET_DIR:=${TMPDIR:-/tmp}/integrator-eval-target}"
export CARGO_TARGET_DIR
out="$CARGO_TARGET_DIR/integrator-eval-pkg"
echo "| probe | opt-level | _bg.wasm (bytes) | gzip -9 (bytes) |"
echo "|---|---|---|---|"
for probe in baseline ours de; do
  for profile in release release-o3; do
    (cd "wasm-$probe" && cargo build --quiet --target wasm32-unknown-unknown --profile "$profile")
    rm -rf "$out/$probe-$profile"
    wasm-bindgen --target web --out-dir "$out/$probe-$profile" \
      "$CARGO_TARGET_DIR/wasm32-unknown-unknown/$profile/wasm_$probe.wasm"
    bg="$out/$probe-$profile/wasm_${probe}_bg.wasm"
    raw=$(wc -c < "$bg")
    gz=$(gzip -9 -c "$bg" | wc -c)
    case $profile in release) level='"s"' ;; *) level=3 ;; esac
    echo "| wasm-$probe | $level | $raw | $gz |"
  done
done
