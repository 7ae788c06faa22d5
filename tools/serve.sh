#!/usr/bin/env bash
# Dev server with live reload: http://127.0.0.1:8080/ (PORT=... to change).
# Trunk runs offline and uses only the local wasm-bindgen / wasm-opt (see tools/setup.sh).
# Extra arguments go to `trunk serve`, e.g. `bash tools/serve.sh --release`.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
bash tools/setup.sh
# shellcheck source=tools/env.sh
source tools/env.sh
exec trunk serve --offline --address 127.0.0.1 --port "${PORT:-8080}" "$@"
