#!/usr/bin/env bash
# Configures and builds mrpb with Ninja. Default: Release in ./build.
#   --sanitize   AddressSanitizer + UBSan, RelWithDebInfo, no benchmarks, in ./build-asan
# Other arguments go to CMake.
set -euo pipefail
cd "$(dirname "$0")/.."
dir=build
args=(-DCMAKE_BUILD_TYPE=Release)
if [[ "${1:-}" == "--sanitize" ]]; then
  shift
  dir=build-asan
  args=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DMRPB_SANITIZE=ON -DMRPB_BUILD_BENCHMARKS=OFF)
fi
cmake -S . -B "$dir" -G Ninja "${args[@]}" "$@" >/dev/null
cmake --build "$dir" --parallel "$(nproc)"
