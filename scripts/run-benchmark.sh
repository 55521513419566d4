#!/usr/bin/env bash
# Sets up, builds and runs the main job: every shipped planner on every test of the built-in
# scenarios (results/builtin.db, resumable), then the report, with a replay viewer of each episode
# that did not succeed (docs/viewer.md); its index.html is printed last.
# Extra arguments go to `mrpb suite` (e.g. --seeds 1,2,3). An episode that takes more than 120 s
# of wall time counts as a hang, so a plugin that never returns costs two minutes, not the suite
# (nor the report, which runs such an episode again for its viewer).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
mrpb=build/core/cli/mrpb
# Every planner of the build tree's plugins, as `mrpb plugins` lists them (ids at the line start).
planners=$(MRPB_PLUGIN_PATH= "$mrpb" plugins --brief | awk '!/^ / {print $1}' | paste -sd, -)
"$mrpb" suite --planners "$planners" --scenarios builtin --jobs "$(nproc)" \
  --db results/builtin.db --name builtin --wall-limit 120 "$@"
"$mrpb" report results/builtin.db --out reports/builtin --wall-limit 120
