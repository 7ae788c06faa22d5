#!/usr/bin/env bash
# Full test run (also what CI runs, via .ci/run):
#   1. tools/setup.sh          installs/checks the toolchain (idempotent)
#   2. the style gate          cargo fmt --all --check; cargo clippy -D warnings, natively over the
#                              workspace and for wasm32 over the web crate; the same for the
#                              unpacker (src/unpack, a crate of its own)
#   3. cargo test --workspace  native unit + integration tests of both crates (incl. proptest),
#                              then the unpacker's
#   4. trunk build --release --offline   -> dist/
#   5. node --test tests/e2e/*.spec.mjs  Playwright + Debian chromium against dist/ served under
#                                        /course/impacts/ by tools/static-server.mjs
# Ends with a line "N passed, N failed" summing cargo's and node's counts (a failed step that
# ran no test, e.g. a build error, counts as 1 failed). Exits non-zero on any failure.
# Options for local iteration: --skip-cargo, --skip-build (reuse dist/), --e2e-only (= both).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

SKIP_CARGO=0 SKIP_BUILD=0
for a in "$@"; do
  case "$a" in
    --skip-cargo) SKIP_CARGO=1 ;;
    --skip-build) SKIP_BUILD=1 ;;
    --e2e-only) SKIP_CARGO=1; SKIP_BUILD=1 ;;
    *) echo "usage: tools/test.sh [--skip-cargo] [--skip-build] [--e2e-only]" >&2; exit 2 ;;
  esac
done

OUT="$ROOT/tools/out"
mkdir -p "$OUT"
PASSED=0 FAILED=0 STEP="setup" CARGO_SUMMARY="not run" NODE_SUMMARY="not run"
START=$SECONDS

finish() {
  local rc=$?
  trap - EXIT
  set +e
  echo
  echo "== summary ($((SECONDS - START)) s) =="
  echo "cargo test: $CARGO_SUMMARY"
  echo "e2e (node --test): $NODE_SUMMARY"
  if [ "$rc" -ne 0 ] && [ "$FAILED" -eq 0 ]; then
    echo "step '$STEP' failed (exit $rc)"
    FAILED=1
  fi
  echo "$PASSED passed, $FAILED failed"
  exit "$rc"
}
trap finish EXIT

step() { STEP="$1"; echo; echo "== $1 =="; }

step "setup"
bash tools/setup.sh
# shellcheck source=tools/env.sh
source tools/env.sh

if [ "$SKIP_CARGO" = 0 ]; then
  step "style gate (rustfmt, clippy)"
  cargo fmt --all --check
  cargo clippy --workspace --all-targets -- -D warnings
  cargo clippy -p impacts --target wasm32-unknown-unknown --all-targets -- -D warnings
  UNPACK=(--manifest-path src/unpack/Cargo.toml)
  cargo fmt "${UNPACK[@]}" --check
  CARGO_TARGET_DIR=target/unpack cargo clippy "${UNPACK[@]}" --all-targets -- -D warnings
  CARGO_TARGET_DIR=target/unpack cargo clippy "${UNPACK[@]}" --lib --target wasm32-unknown-unknown -- -D warnings

  step "cargo test"
  t0=$SECONDS
  set +e
  cargo test --workspace 2>&1 | tee "$OUT/cargo-test.log"
  rc=${PIPESTATUS[0]}
  if [ "$rc" -eq 0 ]; then
    CARGO_TARGET_DIR=target/unpack cargo test "${UNPACK[@]}" 2>&1 | tee -a "$OUT/cargo-test.log"
    rc=${PIPESTATUS[0]}
  fi
  set -e
  read -r cp cf < <(awk '/^test result: /{ for (i=1;i<=NF;i++) { if ($(i+1) ~ /^passed;?$/) p+=$i; if ($(i+1) ~ /^failed;?$/) f+=$i } } END { print p+0, f+0 }' "$OUT/cargo-test.log")
  PASSED=$((PASSED + cp)); FAILED=$((FAILED + cf))
  CARGO_SUMMARY="$cp passed, $cf failed ($((SECONDS - t0)) s)"
  [ "$rc" -eq 0 ] || { echo "cargo test failed (exit $rc)"; exit "$rc"; }
fi

if [ "$SKIP_BUILD" = 0 ]; then
  step "trunk build --release --offline"
  t0=$SECONDS
  trunk build --release --offline
  echo "built dist/ in $((SECONDS - t0)) s:"
  ls -l dist/
fi
[ -f dist/index.html ] || { echo "dist/index.html missing"; exit 1; }

step "end-to-end tests (node --test, chromium)"
t0=$SECONDS
rm -rf "$OUT/e2e"
shopt -s nullglob
SPECS=(tests/e2e/*.spec.mjs)
shopt -u nullglob
[ "${#SPECS[@]}" -gt 0 ] || { echo "no tests/e2e/*.spec.mjs"; exit 1; }
# Node 20 does not look for *.spec.mjs in a directory argument: pass the files.
set +e
node --test --test-concurrency=1 \
  --test-reporter=spec --test-reporter-destination=stdout \
  --test-reporter=tap --test-reporter-destination="$OUT/e2e.tap" \
  "${SPECS[@]}"
rc=$?
set -e
read -r np nf < <(awk '/^# pass /{p=$3} /^# fail /{f+=$3} /^# cancelled /{f+=$3} END { print p+0, f+0 }' "$OUT/e2e.tap")
PASSED=$((PASSED + np)); FAILED=$((FAILED + nf))
NODE_SUMMARY="$np passed, $nf failed ($((SECONDS - t0)) s; screenshots in tools/out/e2e/)"
[ "$rc" -eq 0 ] || { echo "e2e tests failed (exit $rc)"; exit "$rc"; }
