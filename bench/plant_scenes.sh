#!/usr/bin/env bash
# The plant-scenes harness (issue 16): MR-MHA* (w1 10, w2 100, the default budget) and wA* (w 100) on the
# seeded random starts of every goal of the issue-16 scenes, planning phase only. Records the machine and
# the command lines in OUT_DIR, one JSON per scene, goal and planner, and prints a Markdown table: per scene
# and goal, for each planner, solved / no_solution / other outcomes of the runs, and the median expansions
# and plan time of the solved runs (of the no_solution runs where none is solved).
#
# Usage: bash bench/plant_scenes.sh [BUILD_DIR] [OUT_DIR]
#   env: STARTS (10), SEED (1), THREADS (2), WASTAR_BUDGET (30000: wA* fails almost every run at its budget,
#        and a 200 000-expansion failure costs 10-20 s), SCENES (the list below)
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD=${1:-$ROOT/build/release}
OUT=${2:-$BUILD/plant-scenes}
STARTS=${STARTS:-10}
SEED=${SEED:-1}
THREADS=${THREADS:-2}
WASTAR_BUDGET=${WASTAR_BUDGET:-30000}
SCENES=${SCENES:-"aisle_door cable_tray cluttered_hall duct_then_ladder mezzanine_ladder stairs_thesis turned_stairs unreachable_island"}
MRMHA=$BUILD/apps/mrmha
if [[ ! -x $MRMHA ]]; then
  echo "plant_scenes: $MRMHA not found; build first (cmake --build $BUILD --target mrmha_cli)" >&2
  exit 2
fi
mkdir -p "$OUT"
source "$ROOT/bench/harness_common.sh"
harness_machine "$OUT" "$ROOT" "starts: $STARTS, seed: $SEED, threads: $THREADS, wA* budget: $WASTAR_BUDGET"
: >"$OUT/commands.txt"
for scene in $SCENES; do
  file=$ROOT/scenes/$scene.yaml
  # The goals, in the order the scene lists them (`mrmha scene` prints one line per goal).
  mapfile -t goals < <("$MRMHA" scene --scene "$file" | sed -n "s/^goal *'\([^']*\)'.*/\1/p")
  for goal in "${goals[@]}"; do
    for planner in mrmha wastar; do
      extra=()
      [[ $planner == wastar ]] && extra=(--max-expansions "$WASTAR_BUDGET")
      # The thesis's 0.25 m risers need the footstep set whose steps climb 0.26 m (docs/macro_actions.md).
      [[ $scene == stairs_thesis ]] && extra+=(--footsteps "$ROOT/robots/atlas_v3_footsteps_rise25.yaml")
      cmd=("$MRMHA" plan --scene "$file" --goal "$goal" --random-starts "$STARTS" --seed "$SEED" --threads "$THREADS"
        --no-track --quiet --planner "$planner" "${extra[@]}" --json "$OUT/$scene.$goal.$planner.json")
      echo "\$ ${cmd[*]}" >>"$OUT/commands.txt"
      printf 'plant_scenes: %s %s %s\n' "$scene" "$goal" "$planner" >&2
      "${cmd[@]}" >/dev/null || true  # exit 3: some plan not solved (the JSON says which)
    done
  done
done
python3 - "$OUT" <<'EOF'
import glob, json, os, statistics, sys
out = sys.argv[1]
rows = {}
for path in sorted(glob.glob(os.path.join(out, "*.json"))):
    scene, goal, planner = os.path.basename(path)[:-5].rsplit(".", 2)
    runs = json.load(open(path))["runs"]
    solved = [r for r in runs if r["status"] == "solved"]
    none = [r for r in runs if r["status"] == "no_solution"]
    other = {}
    for r in runs:
        if r["status"] not in ("solved", "no_solution"):
            other[r["status"]] = other.get(r["status"], 0) + 1
    basis = solved or none
    med_e = statistics.median(r["expansions"] for r in basis) if basis else float("nan")
    med_t = statistics.median(r["seconds"] for r in basis) if basis else float("nan")
    rows.setdefault((scene, goal), {})[planner] = (len(runs), len(solved), len(none), other, med_e, med_t)
print("\n| scene | goal | MR-MHA* solved | no_solution | not solved | median expansions | median s | wA* solved | no_solution | not solved | median expansions |")
print("|---|---|---:|---:|---|---:|---:|---:|---:|---|---:|")
def cells(p):
    n, s, ns, other, e, t = p
    o = ", ".join(f"{k} {v}" for k, v in sorted(other.items())) or "-"
    num = lambda x, fmt: "-" if x != x else format(x, fmt)  # NaN: no run to take a median of
    return f"{s}/{n} | {ns} | {o} | {num(e, '.0f')} | {num(t, '.3f')}"
for (scene, goal), p in sorted(rows.items()):
    m = cells(p["mrmha"]) if "mrmha" in p else "- | - | - | - | -"
    w = cells(p["wastar"]).rsplit(" | ", 1)[0] if "wastar" in p else "- | - | - | -"
    print(f"| {scene} | {goal} | {m} | {w} |")
EOF
