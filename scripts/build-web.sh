#!/usr/bin/env bash
# Builds the workbench for the browser into target/web/ (index.html at its root): the same app
# compiled for wasm32-unknown-unknown (the core without threads and run-time SIMD dispatch: the
# same pixels), bound by wasm-bindgen-cli at exactly the version in Cargo.lock (installed by
# `cargo install` when missing), optionally shrunk by wasm-opt (WASM_OPT=1).
# Serve it with: python3 -m http.server --directory target/web
set -euo pipefail
cd "$(dirname "$0")/.."

rustup target add wasm32-unknown-unknown >/dev/null
version=$(awk '/^name = "wasm-bindgen"$/ { getline; gsub(/version = |"/, ""); print; exit }' Cargo.lock)
have=$(wasm-bindgen --version 2>/dev/null | awk '{print $2}' || true)
if [ "$have" != "$version" ]; then
  echo "build-web: installing wasm-bindgen-cli $version (found: ${have:-none})" >&2
  # --debug: it builds in 2 min instead of 4 (measured here) and binds this module in 7 s
  # instead of 5, byte for byte the same output.
  cargo install wasm-bindgen-cli --version "$version" --debug
fi

target_dir=${CARGO_TARGET_DIR:-target}
cargo build --profile web --locked --target wasm32-unknown-unknown --bin cg-workbench
out=target/web
rm -rf "$out"
mkdir -p "$out"
wasm-bindgen --target web --no-typescript --remove-name-section --remove-producers-section --out-dir "$out" --out-name cg-workbench \
  "$target_dir/wasm32-unknown-unknown/web/cg-workbench.wasm"
# wasm-opt shrinks the module further, but Debian 12's binaryen (version 108) turns
# wasm-bindgen's externref table into a funcref table: the page then fails at start
# ("WebAssembly.Table.set(): Argument 1 is invalid for table"; seen here). So it runs only when
# asked for, with a newer binaryen: WASM_OPT=1 scripts/build-web.sh
if [ "${WASM_OPT:-0}" = 1 ]; then
  wasm-opt -Os --enable-bulk-memory --enable-nontrapping-float-to-int --enable-sign-ext \
    --enable-mutable-globals --enable-reference-types --enable-multivalue \
    "$out/cg-workbench_bg.wasm" -o "$out/cg-workbench_bg.wasm"
fi
cp web/index.html "$out/"
cp assets/icon/cg-workbench-32.png "$out/favicon.png"
echo "build-web: $(du -cb "$out"/* | tail -1 | cut -f1) bytes in $out" >&2
