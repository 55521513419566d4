#!/usr/bin/env bash
# Installs mrpb's build and run dependencies from Debian 12 packages.
# Idempotent: only packages that are missing are installed.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev libbox2d-dev
  coinor-libipopt-dev libnlopt-cxx-dev
  libompl-dev libboost-serialization-dev libboost-filesystem-dev
  libboost-system-dev libboost-program-options-dev libode-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libpugixml-dev
  libsqlite3-dev libssl-dev libgtest-dev libgmock-dev libbenchmark-dev
  zlib1g-dev  # frames for `mrpb view` are zlib-compressed
  python3 python3-matplotlib python3-numpy
  ompl-demos time  # OMPL's ompl_benchmark_statistics (tests of export-ompl); /usr/bin/time -v
  libbenchmark-tools python3-scipy  # compare.py for Google Benchmark JSON
  chromium  # headless, for the tests that load the report and the viewer
  clang libfuzzer-14-dev  # scripts/fuzz.sh: libFuzzer targets of tests/fuzz
  slurmctld slurmd slurm-client munge  # the e2e test of `mrpb slurm` starts a one-node Slurm
  abi-compliance-checker abi-dumper  # tests/abi: planner.h against the ABI 1.0 baseline
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]} == 0)); then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

echo "setup: installing ${missing[*]}"
sudo_cmd=()
if [[ $(id -u) -ne 0 ]]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
