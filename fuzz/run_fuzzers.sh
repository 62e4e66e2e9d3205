#!/usr/bin/env bash
# Runs the libFuzzer targets of fuzz/ (built in BUILD_DIR, see docs/testing.md, "Fuzzing").
#
#   bash fuzz/run_fuzzers.sh BUILD_DIR SECONDS [TARGET...]
#
# Each target runs SECONDS (libFuzzer -max_total_time), JOBS (default 2) targets at a time,
# on its corpus BUILD_DIR/corpus/TARGET, seeded from the repository's own files (scenes/,
# robots/, data/movingai/ small files, tests/) on first use; new inputs stay there for the
# next run. Any crash, sanitizer report, leak, out-of-memory (-rss_limit_mb=2048) or slow
# input (-timeout=25 s) fails the run: the input is kept as BUILD_DIR/artifacts/TARGET/...
# and its log as BUILD_DIR/logs/TARGET.log. Exit status 0 when every target ran clean.
#
# FUZZ_FORK=1 (for long local runs) runs libFuzzer's fork mode and goes on after findings
# (-ignore_crashes -ignore_ooms -ignore_timeouts); the findings are still saved and reported.
set -euo pipefail
(($# >= 2)) || { sed -n '3,14p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD=$(cd "$1" && pwd)
SECONDS_EACH=$2
shift 2
ALL=(fuzz_movingai_map fuzz_movingai_scen fuzz_multilevel_scene fuzz_scene_yaml fuzz_footstep_set
  fuzz_robot_description fuzz_pose_file fuzz_urdf fuzz_mesh fuzz_plan_json)
TARGETS=("$@")
((${#TARGETS[@]} > 0)) || TARGETS=("${ALL[@]}")
JOBS=${JOBS:-2}

# seed TARGET: copies the repository files for TARGET into its corpus (once).
seed() {
  local t=$1 dir=$BUILD/corpus/$1 f
  [[ -d $dir ]] && return 0
  mkdir -p "$dir"
  case $t in
    fuzz_movingai_map) for f in "$ROOT"/data/movingai/*.map "$ROOT"/tests/cli/*.map; do
        if [[ $(stat -c %s "$f") -le 20000 ]]; then cp "$f" "$dir/"; fi; done ;;
    fuzz_movingai_scen) for f in "$ROOT"/data/movingai/*.scen; do
        if [[ $(stat -c %s "$f") -le 30000 ]]; then cp "$f" "$dir/"; fi; done ;;
    fuzz_multilevel_scene) cp "$ROOT"/scenes/*.txt "$dir/" ;;
    fuzz_scene_yaml) cp "$ROOT"/scenes/*.yaml "$dir/"; cp "$ROOT"/tests/world/hostile/*.yaml "$dir/" 2>/dev/null || true ;;
    fuzz_footstep_set) cp "$ROOT"/robots/*footsteps*.yaml "$dir/" ;;
    fuzz_robot_description) cp "$ROOT"/robots/test_biped.yaml "$ROOT"/robots/atlas_v3.yaml "$ROOT"/robots/test_malformed/*.yaml "$dir/" ;;
    fuzz_pose_file) cp "$ROOT"/scenes/*.pose "$ROOT"/tests/cli/*.pose "$dir/"
      printf 'base 0 0 0 0\njoint l_hip 0.1\n' >"$dir/biped.pose" ;;
    fuzz_urdf) for f in "$ROOT"/robots/*.urdf "$ROOT"/robots/test_malformed/*.urdf "$ROOT"/tests/robot/hostile/*.urdf; do
        if [[ -f $f && $(stat -c %s "$f") -le 30000 ]]; then cp "$f" "$dir/"; fi; done ;;
    fuzz_mesh)  # first byte: the extension (0 .stl, 1 .dae, 2 .obj, 3 .ply)
      local i=0
      for f in "$ROOT"/robots/meshes/* "$ROOT"/robots/test_malformed/meshes/* "$ROOT"/tests/robot/hostile/*.dae; do
        [[ -f $f ]] || continue
        case $f in *.stl) p='\x00' ;; *.dae) p='\x01' ;; *.obj) p='\x02' ;; *.ply) p='\x03' ;; *) continue ;; esac
        { printf "$p"; cat "$f"; } >"$dir/seed_$i"; i=$((i + 1))
      done ;;
    fuzz_plan_json) for f in "$ROOT"/tests/cli/*.json "$ROOT"/tests/fullbody/*.json; do
        if [[ -f $f && $(stat -c %s "$f") -le 30000 ]]; then cp "$f" "$dir/"; fi; done
      if [[ -z $(ls -A "$dir") ]]; then printf '{"scene": "s.yaml", "goal": "g", "robot": "r", "representations": "all", "runs": []}' >"$dir/min.json"; fi ;;
    *) echo "run_fuzzers.sh: unknown target $t" >&2; return 2 ;;
  esac
  # An `[[ ]] && cp` as the last command made seed() fail when the last file was skipped, and
  # run_one (set -e) then ended silently: fuzz_urdf never ran. Every loop above uses `if` now.
  return 0
}

run_one() {
  local t=$1 exe=$BUILD/fuzz/$1 status=0
  [[ -x $exe ]] || { echo "run_fuzzers.sh: $exe is not built" >&2; return 2; }
  if ! seed "$t"; then
    echo "run_fuzzers.sh: $t: could not seed its corpus in $BUILD/corpus/$t" >&2
    return 2
  fi
  mkdir -p "$BUILD/artifacts/$t" "$BUILD/logs"
  local opts=(-max_total_time="$SECONDS_EACH" -timeout=25 -rss_limit_mb=2048 -max_len=32768 -print_final_stats=1
    -artifact_prefix="$BUILD/artifacts/$t/")
  if [[ ${FUZZ_FORK:-0} == 1 ]]; then opts+=(-fork=1 -ignore_crashes=1 -ignore_ooms=1 -ignore_timeouts=1); fi
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    LSAN_OPTIONS=suppressions="$ROOT/fuzz/lsan.supp":print_suppressions=0 \
    "$exe" "${opts[@]}" "$BUILD/corpus/$t" >"$BUILD/logs/$t.log" 2>&1 || status=$?
  local runs
  # The executions: libFuzzer's final stats, or (fork mode, FUZZ_FORK=1) its last "#N: cov: ..." line.
  runs=$(grep -E 'stat::number_of_executed_units|^#[0-9]+.*DONE|^#[0-9]+: cov:' "$BUILD/logs/$t.log" | tail -n 1 || true)
  local found
  found=$(find "$BUILD/artifacts/$t" -type f | wc -l)
  if ((status != 0)) || ((found > 0)); then
    echo "run_fuzzers.sh: $t FAILED (exit $status, $found artifacts in $BUILD/artifacts/$t); log: $BUILD/logs/$t.log" >&2
    grep -E 'ERROR|SUMMARY|Test unit written' "$BUILD/logs/$t.log" | head -n 20 >&2 || true
    return 1
  fi
  echo "run_fuzzers.sh: $t clean: ${runs:-?}"
}

failed=0
pids=()
names=()
for t in "${TARGETS[@]}"; do
  run_one "$t" &
  pids+=($!)
  names+=("$t")
  if ((${#pids[@]} >= JOBS)); then
    wait "${pids[0]}" || failed=1
    pids=("${pids[@]:1}")
    names=("${names[@]:1}")
  fi
done
for p in "${pids[@]}"; do wait "$p" || failed=1; done
exit $failed
