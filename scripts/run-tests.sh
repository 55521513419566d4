#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine (packages), builds, runs every test with CTest, then runs
# each libFuzzer target for 20 s (scripts/fuzz.sh, its own build in ./build-fuzz).
#   --sanitize   the same tests on an AddressSanitizer + UBSan build (./build-asan), no fuzzing
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
dir=build
if [[ "${1:-}" == "--sanitize" ]]; then
  dir=build-asan
  # Plugins run inside forked workers; a sanitizer report must fail the test, not hide.
  export ASAN_OPTIONS=abort_on_error=0:detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
fi
bash scripts/build.sh "$@"
ctest --test-dir "$dir" --output-on-failure --parallel "$(nproc)" --timeout 900
if [[ "$dir" == build ]]; then
  bash scripts/fuzz.sh 20
fi
