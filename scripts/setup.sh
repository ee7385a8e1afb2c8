#!/usr/bin/env bash
# Installs what the build and the tests need, skipping whatever is already there.
# Usage: scripts/setup.sh [native|wasm|all]   (default: all)
#   native: nothing beyond cargo (the core and the CLI)
#   wasm:   wasm32 target, wasm-bindgen-cli (pinned to Cargo.lock), wasm-pack, trunk,
#           chromium + chromedriver (apt), playwright-core and axe-core (npm, in tests/e2e),
#           esbuild (npm, in scripts/: the post-build step bundles the one-file page), and the
#           crates of every target (cargo fetch), so later builds need no network.
# wasm-opt is not used: Debian's binaryen (108) breaks the externref table that
# wasm-bindgen 0.2.130 emits (the page fails with "WebAssembly.Table.set(): Argument 1 is
# invalid"), so the page is built with data-wasm-opt="0" and wasm-pack with wasm-opt = false.
set -euo pipefail
cd "$(dirname "$0")/.."
what="${1:-all}"
export PATH="${CARGO_HOME:-$HOME/.cargo}/bin:$PATH"

log() { printf '[setup] %s\n' "$*" >&2; }
# timed NAME CMD...: runs CMD and logs how long the step took (the setup figures of docs/bench/performance.md).
timed() {
  local name="$1" t0; shift; t0=$(date +%s)
  "$@"
  log "step $name: $(( $(date +%s) - t0 )) s"
}

# The wasm-bindgen CLI must equal the wasm-bindgen crate in Cargo.lock, or trunk and
# wasm-pack try to download a matching one (which fails on machines without GitHub).
bindgen_version() {
  awk '/^name = "wasm-bindgen"$/{getline; gsub(/[^0-9.]/,""); print; exit}' Cargo.lock
}

# What downloads (apt, npm, crates) runs in the background while the tools compile: the
# compiles use both cores, the downloads the network. Each background step's log and exit
# status are kept in $bg and checked before setup says it is ready.
bg="$(mktemp -d)"
trap 'rm -rf "$bg"' EXIT
background() {
  local name="$1"; shift
  ( set +e; "$@" >"$bg/$name.log" 2>&1; echo $? >"$bg/$name.rc" ) &
}
wait_background() {
  wait
  local failed=0 f
  for f in "$bg"/*.rc; do
    [ -e "$f" ] || continue
    local name; name="$(basename "$f" .rc)"
    cat "$bg/$name.log" >&2
    if [ "$(cat "$f")" != 0 ]; then log "$name failed"; failed=1; fi
  done
  return $failed
}

apt_packages() {
  SUDO=""; [ "$(id -u)" = 0 ] || SUDO="sudo"
  timed apt-update $SUDO apt-get update -qq
  timed apt-install env DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "$@"
}

# The three tools are compiled with one profile and into one target directory, so the
# crates they share at the same version and features compile once. trunk's own release
# profile asks for fat LTO and one codegen unit: the slowest build of the three, for a
# program that mostly starts other programs; the shared profile drops both.
TOOLS_TARGET="${CARGO_HOME:-$HOME/.cargo}/jpiaco-tools-target"
tool_install() {
  CARGO_PROFILE_RELEASE_LTO=false CARGO_PROFILE_RELEASE_CODEGEN_UNITS=16 \
    cargo install --target-dir "$TOOLS_TARGET" "$@"
}

install_wasm() {
  if ! rustup target list --installed | grep -qx wasm32-unknown-unknown; then
    log "adding rust target wasm32-unknown-unknown"
    timed wasm32-target rustup target add wasm32-unknown-unknown
  fi
  missing=""
  command -v chromium >/dev/null 2>&1 || missing="$missing chromium"
  command -v chromedriver >/dev/null 2>&1 || missing="$missing chromium-driver"
  if [ -n "$missing" ]; then
    log "installing apt packages:$missing (in the background)"
    # shellcheck disable=SC2086
    background apt apt_packages $missing
  fi
  if [ -f tests/e2e/package.json ] && { [ ! -d tests/e2e/node_modules/playwright-core ] ||
    [ ! -d tests/e2e/node_modules/typescript ] || [ ! -d tests/e2e/node_modules/axe-core ]; }; then
    log "installing playwright-core, typescript and axe-core (npm, no browser download; in the background)"
    background npm timed npm env -C tests/e2e npm install --no-audit --no-fund --silent
  fi
  if [ ! -d scripts/node_modules/esbuild ]; then
    log "installing esbuild (npm, in scripts/; bundles the one-file page; in the background)"
    background npm-build timed npm-build env -C scripts npm install --no-audit --no-fund --silent
  fi
  background cargo-fetch timed cargo-fetch cargo fetch --quiet
  want="$(bindgen_version)"
  have="$(wasm-bindgen --version 2>/dev/null | awk '{print $2}' || true)"
  if [ -n "$want" ] && [ "$want" != "$have" ]; then
    log "installing wasm-bindgen-cli $want (have: ${have:-none})"
    timed wasm-bindgen-cli tool_install wasm-bindgen-cli --version "$want" --force
  fi
  if ! command -v wasm-pack >/dev/null 2>&1; then
    log "installing wasm-pack"
    timed wasm-pack tool_install wasm-pack --locked
  fi
  if ! command -v trunk >/dev/null 2>&1; then
    log "installing trunk 0.21.14"
    timed trunk tool_install trunk --version 0.21.14 --locked
  fi
  wait_background
}

# CI runs clippy and rustdoc; rustup toolchains may come without clippy.
install_native() {
  if ! cargo clippy --version >/dev/null 2>&1; then
    log "adding rust component clippy"
    timed clippy rustup component add clippy
  fi
}

case "$what" in
  native) install_native ;;
  wasm|all) install_native; install_wasm ;;
  *) echo "usage: scripts/setup.sh [native|wasm|all]" >&2; exit 2 ;;
esac
[ "$what" = native ] || rm -rf "$TOOLS_TARGET"
log "ready ($what)"
