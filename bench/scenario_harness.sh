#!/usr/bin/env bash
# Scenario harness (the shape of thesis Fig. 2.11 on the multi-level test bed):
# wA*, SMHA* (MR-MHA* with sharing always), MR-MHA* with independent queues
# (never) and MR-MHA* with Sharing-on-Demand, on the same seeded starts of
# every scene in scenes/*.txt, with the thesis weights (w1 = 10, w2 = 100).
# Records the machine, the command lines and every run (JSON per scene) in
# OUT_DIR, and prints one table per scene.
#
# Usage: bash bench/scenario_harness.sh [BUILD_DIR] [OUT_DIR]   (env: STARTS, SEED, THREADS)
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD=${1:-$ROOT/build/release}
OUT=${2:-$BUILD/scenario-harness}
STARTS=${STARTS:-200}
SEED=${SEED:-1}
THREADS=${THREADS:-1}
MRMHA=$BUILD/apps/mrmha
if [[ ! -x $MRMHA ]]; then
  echo "scenario_harness: $MRMHA not found; build first (cmake --build $BUILD --target mrmha_cli)" >&2
  exit 2
fi
mkdir -p "$OUT"
source "$ROOT/bench/harness_common.sh"
harness_machine "$OUT" "$ROOT" "starts: $STARTS, seed: $SEED, threads: $THREADS"
PLANNERS=wastar,smha,mrmha:never:round_robin,mrmha:on_demand:round_robin,mrmha:on_demand:dts
for scene in "$ROOT"/scenes/*.txt; do
  name=$(basename "$scene" .txt)
  cmd=("$MRMHA" multi --scene "$scene" --planner "$PLANNERS" --starts "$STARTS" --seed "$SEED" --threads "$THREADS"
    --w1 10 --w2 100)
  echo
  echo "\$ ${cmd[*]}" | tee -a "$OUT/commands.txt"
  "${cmd[@]}" --json="$OUT/$name.json" >/dev/null
  "${cmd[@]}"
done
