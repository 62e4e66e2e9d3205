#!/usr/bin/env bash
# Regenerates the step data set of the macro-actions (docs/macro_actions.md, "Data set"; issue 18, point 1):
# writes stair flight scenes (8 treads, rises 0.10-0.20 m by 0.02, runs 0.28-0.30 m by 0.01: 18 flights,
# each onto a landing, the format of docs/scenes.md) into a scene directory, builds the mrmha tool (Release)
# and runs `mrmha macro dataset` over them: each flight planned from (2.0, 2.5) to its goal 'upstairs',
# its stairs tracked in full body, the tracked motions cut into steps at the contact changes.
# Runs below 0.28 m are not in it: the footstep lattice plans no flight of treads 0.26 m deep or less
# (measured: 0.18-0.26 m time out), so the step length is the run, 0.28-0.30 m.
#
# Usage: bash scripts/macro_dataset.sh [OUT [SCENE_DIR]]
#        (default OUT build/release/macro_steps.txt, SCENE_DIR build/release/macro_flights)
#        MACRO_THREADS=T: threads of each tracking search (default 1).
#        MRMHA=path: use this mrmha binary instead of building build/release.
#        SMALL=FILE: also write the small data set of the tests to FILE (data/macro/steps_small.txt is made so):
#            steps 0, 1, 4 and 5 (the first left and right step off the floor, two in the middle of the flight)
#            of the flights of runs 0.28 and 0.30 m.
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$ROOT"
OUT=${1:-build/release/macro_steps.txt}
SCENES=${2:-build/release/macro_flights}
if [[ -z ${MRMHA:-} ]]; then
  bash scripts/setup.sh
  source scripts/build_common.sh
  mrmha_configure build/release -DCMAKE_BUILD_TYPE=Release
  cmake --build build/release -j"${JOBS:-$(nproc)}" --target mrmha_cli >/dev/null
  MRMHA=build/release/apps/mrmha
fi
mkdir -p "$SCENES"
rm -f "$SCENES"/flight_*.yaml
for rise in 0.10 0.12 0.14 0.16 0.18 0.20; do
  for run in 0.28 0.29 0.30; do
    # The staircase's first tread's front edge at x 4; the landing (the last rise) at 8 treads' run, z 9 rises.
    awk -v rise="$rise" -v run="$run" 'BEGIN {
      steps = 8; x0 = 4.0; edge = x0 + steps * run; top = (steps + 1) * rise
      printf "# A flight of stairs for the macro-action data set (scripts/macro_dataset.sh): rise %.2f, run %.2f.\n", rise, run
      printf "version: 1\nname: flight_r%03d_t%03d\n", rise * 1000 + 0.5, run * 1000 + 0.5
      printf "ground: {min: [0, 0], max: [12, 5], z: 0, thickness: 0.1}\n"
      printf "staircases:\n  - {name: flight, steps: %d, rise: %.3f, run: %.3f, width: 1.2, pose: {x: %.3f, y: 2.5, yaw: 0}, handrails: both}\n", steps, rise, run, x0
      printf "platforms:\n  - {name: landing, size: [3, 3], thickness: 0.2, pose: {x: %.4f, y: 2.5, z: %.4f}, legs: {size: 0.2}}\n", edge + 1.5, top
      printf "goals:\n  - {name: upstairs, pose: {x: %.4f, y: 2.5, z: %.4f, yaw: 0}}\n", edge + 1.8, top
      printf "start: {min: [0.5, 0.5], max: [3.2, 4.5], z: 0}\n"
    }' > "$SCENES/flight_r$(printf '%03d' "$(awk -v r="$rise" 'BEGIN{printf "%d", r*1000+0.5}')")_t$(awk -v r="$run" 'BEGIN{printf "%03d", r*1000+0.5}').yaml"
  done
done
"$MRMHA" macro dataset --scenes "$SCENES" --goal upstairs --start 2.0,2.5,0 --threads "${MACRO_THREADS:-1}" \
  --out "$OUT"
if [[ -n ${SMALL:-} ]]; then
  # A record is its 'step' line and the frame lines up to the next one; the header is kept.
  awk '/^step / { started = 1; n = split($3, p, ":"); k = p[n]
                   keep = ($3 ~ /_t(280|300):/) && (k == 0 || k == 1 || k == 4 || k == 5) }
       keep || !started { print }' "$OUT" > "$SMALL"
  echo "small data set: $(grep -c '^step ' "$SMALL") steps -> $SMALL"
fi
