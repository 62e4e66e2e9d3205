#!/usr/bin/env bash
# The main job: install what is missing, build the mrmha tool (Release) and plan
# on the default scene, scenes/industrial.yaml, for the default robot (Atlas
# v3), with MR-MHA* over the bipedal, ladder and crawl representations at once
# (thesis Fig. 2.5; w1 10, w2 100, 1 thread): from the start (10, 4) on the
# ground to goal1 on platform_a (by stairs_a or ladder_a, whichever the search
# finds) and to goal2 on platform_b (up stairs_b). Prints each plan (route,
# segments per representation, transitions, cost, proven bound, statistics) and writes
# build/plan_goal1.svg / .json and build/plan_goal2.svg / .json. Each plan is then
# tracked in full body (`mrmha plan`'s tracking phase, docs/plan.md): the segments
# a controller executes by the controller model, the stairs by the full-body
# search (2 threads), joined, every motion checked by the validator; the whole
# trajectory goes into the JSON, tracked configurations into the SVG, and build/plan_goal1.html / _goal2.html
# show it all in 3D, animated (docs/viewer.md: open the file in a browser, it fetches nothing).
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
  # Both phases (thesis Fig. 2.2): the plan over all representations, then its tracking phase - every segment
  # a controller executes by the controller model, the others (the stairs) by the tracking search, joined and
  # checked by the independent validator (exact mode); the whole full-body trajectory in the JSON.
  echo "== plan and full body to $goal =="
  # Planning on one thread: two threads make a different plan on every run (issue 16), and about half of those
  # goal2 plans are not tracked yet (docs/fullbody.md, "Known gaps"); the tracking phase on two.
  build/release/apps/mrmha plan --scene scenes/industrial.yaml --goal "$goal" --start 10,4,0 --threads 1 --track-threads 2 \
    --svg "build/plan_$goal.svg" --json "build/plan_$goal.json" --html "build/plan_$goal.html" "$@" | tee "build/plan_$goal.txt" || status=$?
  echo
done
exit "$status"
