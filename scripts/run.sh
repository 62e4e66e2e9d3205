#!/usr/bin/env bash
# The main job: install what is missing, build the mrmha tool (Release) and plan
# on the default scene, scenes/industrial.yaml, for the default robot (Atlas
# v3), with MR-MHA* over the bipedal, ladder and crawl representations at once
# (thesis Fig. 2.5; w1 10, w2 100, 2 threads): from the start (10, 4) on the
# ground to goal1 on platform_a (by stairs_a or ladder_a, whichever the search
# finds) and to goal2 on platform_b (up stairs_b). Prints each plan (route,
# segments per representation, transitions, cost, proven bound, statistics) and writes
# build/plan_goal1.svg / .json and build/plan_goal2.svg / .json; then tracks each
# segment of the plan that no controller executes (the stairs) with the full-body
# search (`mrmha track`, 2 threads) and checks it with the validator, writing
# build/track_<goal>_<segment>.json / .svg.
#
# Usage: bash scripts/run.sh [extra options of `mrmha plan`]
#        bash scripts/run.sh grid [extra options of `mrmha grid`]   the Moving AI benchmark:
#            A* over all 2519 problems of brc202d, checked against the optimal lengths
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$ROOT"
JOBS=${JOBS:-$(nproc)}
bash scripts/setup.sh
source scripts/build_common.sh
mrmha_configure build/release -DCMAKE_BUILD_TYPE=Release
cmake --build build/release -j"$JOBS" --target mrmha_cli >/dev/null
if [[ ${1:-} == grid ]]; then
  shift
  exec build/release/apps/mrmha grid --map data/movingai/brc202d.map --scen data/movingai/brc202d.map.scen --quiet "$@"
fi
status=0
for goal in goal1 goal2; do
  echo "== footsteps to $goal =="
  build/release/apps/mrmha plan --scene scenes/industrial.yaml --goal "$goal" --start 10,4,0 --threads 2 \
    --svg "build/plan_$goal.svg" --json "build/plan_$goal.json" "$@" | tee "build/plan_$goal.txt" || status=$?
  echo
  # The tracking phase: every segment no controller executes ("no (tracking)" in the segment table, whose rows
  # are the segments in order) is tracked in full body and checked by the validator (exact mode).
  segments=$(awk '/^  rep +element/ {t = 1; k = 0; next} t && /^  [a-z]/ {if ($0 ~ /no \(tracking\)$/) print k; k++; next} {t = 0}' \
    "build/plan_$goal.txt")
  for k in $segments; do
    echo "== full body to $goal: segment $k =="
    build/release/apps/mrmha track --scene scenes/industrial.yaml --plan "build/plan_$goal.json" --segment "$k" \
      --threads 2 --json "build/track_${goal}_$k.json" --svg "build/track_${goal}_$k.svg" || status=$?
    echo
  done
done
exit "$status"
