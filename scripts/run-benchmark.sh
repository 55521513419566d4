#!/usr/bin/env bash
# Sets up, builds and runs the main job: the benchmark suite on the built-in scenarios,
# ending in a report whose path is printed last.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
./build/core/cli/mrpb demo "$@"
