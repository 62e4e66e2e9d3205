#!/usr/bin/env bash
# The main job: install what is missing, build the mrmha tool (Release) and run
# the grid benchmark on the Moving AI map brc202d over all 2519 problems of its
# scenario with A*, printing the summary (solved, worst cost ratio against the
# benchmark's optimal lengths, proven bound, expansions per second).
#
# Usage: bash scripts/run.sh [extra options of `mrmha grid`]
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$ROOT"
JOBS=${JOBS:-$(nproc)}
bash scripts/setup.sh
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build/release -j"$JOBS" --target mrmha_cli >/dev/null
exec build/release/apps/mrmha grid --map data/movingai/brc202d.map --scen data/movingai/brc202d.map.scen --quiet "$@"
