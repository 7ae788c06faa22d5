# Source me (bash): puts the project's local tools on PATH. Safe to source repeatedly.
#   node_modules/.bin  -> wasm-opt (npm binaryen 132), playwright-core
#   ~/.cargo/bin       -> trunk, wasm-bindgen
_impacts_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
_impacts_cargo_bin="${CARGO_HOME:-$HOME/.cargo}/bin"
case ":$PATH:" in *":$_impacts_root/node_modules/.bin:"*) ;; *) PATH="$_impacts_root/node_modules/.bin:$PATH" ;; esac
case ":$PATH:" in *":$_impacts_cargo_bin:"*) ;; *) PATH="$_impacts_cargo_bin:$PATH" ;; esac
export PATH
# Trunk must never try to download wasm-bindgen/wasm-opt (no GitHub here): same as `--offline`.
export TRUNK_OFFLINE=true
# Leptos's type erasure of views (`--cfg erase_components`, read by leptos and tachys): the
# same app with far fewer monomorphised view types, about 30 KB less gzip shipped. Only
# for the wasm target, so native tests and tool installs keep their build cache.
export CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUSTFLAGS="--cfg erase_components"
# Chromium for the Playwright tests and the benchmark.
export CHROMIUM_PATH="${CHROMIUM_PATH:-/usr/bin/chromium}"
unset _impacts_root _impacts_cargo_bin
