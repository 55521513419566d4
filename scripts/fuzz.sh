#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz (clang, ASan + UBSan, -DMRPB_FUZZ=ON: mrpb_core and
# the targets only) in ./build-fuzz and runs each for SECONDS (default 20) on a copy of its seed
# corpus in tests/fuzz/corpus/<target>/. Fails on any crash, leak, timeout or out-of-memory,
# keeping the input under build-fuzz/crashes/<target>/ and the log under build-fuzz/logs/.
#   bash scripts/fuzz.sh [SECONDS] [TARGET...]
# MRPB_FUZZ_JOBS sets the build's parallelism (default: nproc); the targets run one at a time.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-20}
shift || true
targets=("$@")
if ((${#targets[@]} == 0)); then
  targets=(pgm map_yaml scenario_yaml gazebo_world params_yaml record_codec results_db)
fi
dir=build-fuzz
CC=clang CXX=clang++ cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DMRPB_FUZZ=ON -DMRPB_BUILD_TESTS=OFF -DMRPB_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$dir" --parallel "${MRPB_FUZZ_JOBS:-$(nproc)}"
mkdir -p "$dir/logs"
failed=()
for t in "${targets[@]}"; do
  work="$dir/corpus/$t"  # a copy: the run adds its finds here, never to the committed seeds
  rm -rf "$work" "$dir/crashes/$t"
  mkdir -p "$work" "$dir/crashes/$t"
  cp tests/fuzz/corpus/"$t"/* "$work"/
  log="$dir/logs/$t.log"
  # -timeout: an input taking 10 s is a hang; -rss_limit_mb also caps single allocations.
  if ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    "$dir/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$dir/crashes/$t/" "$work" >"$log" 2>&1; then
    status=ok
  else
    status=FAILED
    failed+=("$t")
  fi
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  took=$(sed -n 's/^Done [0-9]* runs in \([0-9]*\) second.*/\1/p' "$log" | tail -1)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
  ft=$(grep -o 'ft: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
  echo "fuzz $t: $status, ${runs:-?} executions in ${took:-?} s, cov ${cov:-?}, ft ${ft:-?}"
done
if ((${#failed[@]} > 0)); then
  for t in "${failed[@]}"; do
    echo "fuzz $t failed: log $dir/logs/$t.log, input(s) in $dir/crashes/$t/" >&2
    grep -m3 -E 'ERROR|SUMMARY|Test unit written' "$dir/logs/$t.log" >&2 || true
  done
  exit 1
fi
