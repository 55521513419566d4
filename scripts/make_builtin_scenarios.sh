#!/bin/sh
# Regenerates the built-in suite in scenarios/ (maps in scenarios/maps/) and its pictures in
# docs/scenarios/. Deterministic: the same mrpb build gives the same files.
# usage: scripts/make_builtin_scenarios.sh [path/to/mrpb]
set -eu
cd "$(dirname "$0")/.."
mrpb=${1:-build/core/cli/mrpb}
out=scenarios
gen() { "$mrpb" generate "$@"; }
# Large office and mall at 10 cm cells (keeps the committed maps small; the maze keeps 5 cm, as
# its 0.15 m walls would be one or two cells at 10 cm); the partially unknown
# and dynamic variants share their maps (same kind, seed and size give the same map).
gen office --seed 7 --resolution 0.1 --name office --out $out/office.yaml --map $out/maps/office.yaml --tests 4
gen mall --seed 3 --resolution 0.1 --width 30 --height 30 --name mall --out $out/mall.yaml --map $out/maps/mall.yaml --tests 4
gen maze --seed 5 --name maze --out $out/maze.yaml --map $out/maps/maze.yaml --tests 4
gen house --seed 11 --width 11 --height 9 --name house_a --out $out/house_a.yaml --map $out/maps/house_a.yaml
gen house --seed 12 --width 11 --height 9 --name house_b --out $out/house_b.yaml --map $out/maps/house_b.yaml
gen uturn --seed 2 --name uturn --out $out/uturn.yaml --map $out/maps/uturn.yaml
gen acute --seed 4 --name acute_turn --out $out/acute_turn.yaml --map $out/maps/acute_turn.yaml
# 13.0 x 7.7 m unknown in the middle of the prior, as MRPB's partially unknown office.
gen office --seed 7 --resolution 0.1 --name office_partially_unknown --unknown=-6.5,-3.85,6.5,3.85 --detour 1.4 \
  --out $out/office_partially_unknown.yaml --map $out/maps/office.yaml
gen mall --seed 3 --resolution 0.1 --width 30 --height 30 --name mall_partially_unknown \
  --unknown=-6.5,-3.85,6.5,3.85 --detour 1.4 --out $out/mall_partially_unknown.yaml --map $out/maps/mall.yaml
gen office --seed 7 --resolution 0.1 --name office_dynamic --people 2 --out $out/office_dynamic.yaml --map $out/maps/office.yaml
gen mall --seed 3 --resolution 0.1 --width 30 --height 30 --name mall_dynamic --people 2 \
  --out $out/mall_dynamic.yaml --map $out/maps/mall.yaml
gen crowd --seed 6 --resolution 0.1 --name crowd --out $out/crowd.yaml --map $out/maps/crowd.yaml
/usr/bin/python3 scripts/plot_scenarios.py docs/scenarios $out/*.yaml
