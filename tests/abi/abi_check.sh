#!/usr/bin/env bash
# The planner ABI (planner.h) against the committed ABI 1.0 baseline, with Debian's abi-dumper
# and abi-compliance-checker (docs/writing-a-planner.md, "ABI stability").
#   abi_check.sh dump     CC INCLUDE_DIR OUT_DUMP          the ABI of INCLUDE_DIR/mrpb/planner.h
#   abi_check.sh check    CC INCLUDE_DIR BASELINE WORK_DIR fails (1) on an incompatible change
#   abi_check.sh selftest CC INCLUDE_DIR BASELINE WORK_DIR fails unless the checker reports two
#                                                          deliberate breaks of a copy as such
# Exits 77 (CTest's skip) when a tool is missing.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"

for tool in abi-dumper abi-compliance-checker; do
  if ! command -v "$tool" >/dev/null; then
    echo "SKIP: $tool is not installed (scripts/setup.sh installs it)"
    exit 77
  fi
done

# abi-dumper reads DWARF, so the surface is built with -g -Og; -fvisibility=hidden keeps the
# dump to the one exported function.
dump() {
  local cc=$1 include=$2 out=$3
  local tmp
  tmp=$(mktemp -d)
  "$cc" -shared -fPIC -g -Og -fvisibility=hidden -std=c99 -I"$include" \
    "$here/abi_surface.c" -o "$tmp/libmrpb_planner_abi.so"
  abi-dumper "$tmp/libmrpb_planner_abi.so" -o "$out" -lver 1 -quiet >/dev/null
  rm -rf "$tmp"
}

# Prints the checker's summary; returns its status (0 compatible, 1 not).
compare() {
  local baseline=$1 current=$2 report=$3
  abi-compliance-checker -l mrpb_planner -old "$baseline" -new "$current" \
    -report-path "$report" | grep -E "compatibility|Report:"
}

mode=$1 cc=$2 include=$3
case "$mode" in
  dump)
    dump "$cc" "$include" "$4"
    ;;
  check)
    work=$5
    mkdir -p "$work"
    dump "$cc" "$include" "$work/current.dump"
    if compare "$4" "$work/current.dump" "$work/report.html"; then
      echo "planner.h is compatible with ABI 1.0"
    else
      echo "planner.h breaks ABI 1.0: see $work/report.html"
      exit 1
    fi
    ;;
  selftest)
    work=$5
    # name | sed edit | the field the report must name
    breaks=(
      "reorder|s/double angle_min, angle_increment;/double angle_increment, angle_min;/|angle_min"
      "remove|/const char\* const\* features;/d|features"
    )
    for b in "${breaks[@]}"; do
      IFS='|' read -r name edit field <<<"$b"
      copy="$work/$name/include"
      mkdir -p "$copy/mrpb"
      sed -e "$edit" "$include/mrpb/planner.h" >"$copy/mrpb/planner.h"
      if cmp -s "$include/mrpb/planner.h" "$copy/mrpb/planner.h"; then
        echo "FAIL: the '$name' edit changed nothing: planner.h no longer has what it edits"
        exit 1
      fi
      dump "$cc" "$copy" "$work/$name/broken.dump"
      if compare "$4" "$work/$name/broken.dump" "$work/$name/report.html"; then
        echo "FAIL: the checker called the '$name' break compatible"
        exit 1
      fi
      if ! grep -q "$field" "$work/$name/report.html"; then
        echo "FAIL: the report of the '$name' break does not name '$field'"
        exit 1
      fi
      echo "the '$name' break ($field) is reported as incompatible"
    done
    ;;
  *)
    echo "usage: abi_check.sh dump|check|selftest CC INCLUDE_DIR ..." >&2
    exit 2
    ;;
esac
