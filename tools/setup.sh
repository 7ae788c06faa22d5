#!/usr/bin/env bash
# Idempotent setup of everything the build and the tests need, offline apart from the package
# registries (crates.io, npm, Debian). Skips whatever is already installed. Usage: bash tools/setup.sh
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
# shellcheck source=tools/env.sh
source "$ROOT/tools/env.sh"

TRUNK_VERSION=0.21.14
say() { printf '[setup] %s\n' "$*"; }

# 1. Rust target for the browser build.
if rustup target list --installed | grep -qx wasm32-unknown-unknown; then
  say "rust target wasm32-unknown-unknown: present"
else
  say "rust target wasm32-unknown-unknown: adding"
  rustup target add wasm32-unknown-unknown
fi

# 1b. rustfmt and clippy for the style gate of tools/test.sh.
for component in rustfmt clippy; do
  if rustup component list --installed | grep -q "^$component"; then
    say "rust component $component: present"
  else
    say "rust component $component: adding"
    rustup component add "$component"
  fi
done

# Another `cargo install trunk` (e.g. started by hand) would make us build it twice: wait for it.
wait_for_other_install() {
  local what="$1" waited=0
  while pgrep -f "cargo install $what" >/dev/null 2>&1; do
    [ $((waited % 60)) -eq 0 ] && say "waiting for a running 'cargo install $what' to finish..."
    sleep 5; waited=$((waited + 5))
  done
}

# 2. Trunk.
have_trunk() { command -v trunk >/dev/null 2>&1 && [ "$(trunk --version 2>/dev/null)" = "trunk $TRUNK_VERSION" ]; }
if ! have_trunk; then wait_for_other_install trunk; fi
if have_trunk; then
  say "trunk $TRUNK_VERSION: present"
else
  say "trunk $TRUNK_VERSION: installing (cargo install --locked, ~7 min)"
  cargo install trunk --version "$TRUNK_VERSION" --locked
fi

# 3. wasm-bindgen-cli of exactly the wasm-bindgen version in Cargo.lock.
if [ ! -f Cargo.lock ]; then
  say "Cargo.lock missing: generating it"
  cargo generate-lockfile
fi
WB_VERSION="$(awk '$0=="name = \"wasm-bindgen\"" {getline; gsub(/version = |"/, ""); print; exit}' Cargo.lock)"
if [ -z "$WB_VERSION" ]; then
  echo "[setup] ERROR: no wasm-bindgen package in Cargo.lock" >&2; exit 1
fi
have_wb() { command -v wasm-bindgen >/dev/null 2>&1 && [ "$(wasm-bindgen --version 2>/dev/null)" = "wasm-bindgen $WB_VERSION" ]; }
if ! have_wb; then wait_for_other_install wasm-bindgen-cli; fi
if have_wb; then
  say "wasm-bindgen-cli $WB_VERSION: present"
else
  # Not --locked: its lock pins a webpki-roots release the registry does not serve.
  say "wasm-bindgen-cli $WB_VERSION: installing (~3 min)"
  cargo install wasm-bindgen-cli --version "$WB_VERSION" --force
fi
# Trunk.toml must name the same version, or Trunk (offline) refuses to build.
if ! grep -Eq "^wasm_bindgen *= *\"$WB_VERSION\"" Trunk.toml; then
  echo "[setup] ERROR: Trunk.toml [tools] wasm_bindgen is not \"$WB_VERSION\" (the version in Cargo.lock)" >&2; exit 1
fi

# 4. Chromium + chromedriver (Debian) for the browser tests.
if [ -x /usr/bin/chromium ]; then
  say "chromium: present ($(/usr/bin/chromium --version 2>/dev/null | head -1))"
else
  say "chromium: installing (apt-get)"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq chromium chromium-driver >/dev/null
fi

# 5. xz (Debian xz-utils), which packs the release wasm (tools/post-build.mjs).
if command -v xz >/dev/null 2>&1; then
  say "xz: present ($(xz --version | head -1))"
else
  say "xz: installing (apt-get xz-utils)"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq xz-utils >/dev/null
fi

# 6. npm devDependencies: playwright-core, binaryen (wasm-opt), terser (post-build minifier).
#    Never Debian's binaryen.
if [ ! -d node_modules ] || [ package-lock.json -nt node_modules ] || [ ! -x node_modules/.bin/wasm-opt ] \
  || [ ! -x node_modules/.bin/terser ]; then
  say "npm ci"
  npm ci --no-audit --no-fund --loglevel=error
  touch node_modules
else
  say "node_modules: up to date"
fi
WASM_OPT="$(command -v wasm-opt || true)"
case "$WASM_OPT" in
  "$ROOT/node_modules/.bin/wasm-opt") say "wasm-opt: $(wasm-opt --version)" ;;
  *) echo "[setup] ERROR: wasm-opt on PATH is '$WASM_OPT', expected node_modules/.bin/wasm-opt" >&2; exit 1 ;;
esac

say "ready: $(trunk --version), $(wasm-bindgen --version), node $(node --version)"
