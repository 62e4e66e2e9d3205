#!/usr/bin/env bash
# The whole test suite, exactly as CI runs it (.ci/run calls this script):
#   1. Release build with warnings as errors; every test (ctest; every 4th Moving AI problem).
#   2. Formatting check (clang-format) of every project source.
#   3. The installed CMake package: a consumer project builds and plans against it.
#   4. AddressSanitizer + UndefinedBehaviorSanitizer build (UBSan without its null
#      and alignment checks, below); every test but the threaded ones and the CLI
#      tool's (both run in step 1; the threaded ones in step 5 too), with the Moving
#      AI sweeps thinned to every 20th problem (MRMHA_SCEN_STRIDE; the Release run
#      does every 4th).
#   5. ThreadSanitizer: libtbb rebuilt with TSan from Debian's own source
#      package (docs/threading.md says why), the threaded tests built with
#      -fsanitize=thread against it and run with halt_on_error; no suppressions.
#   6. Fuzzing: the libFuzzer targets of fuzz/ (clang, ASan + UBSan, -O0) built in
#      build/fuzz and run 2 s each, two at a time (10 targets: about 10 s of
#      fuzzing after the build); any crash, leak, sanitizer report, OOM or slow
#      input fails, except leaks allocated inside libassimp (fuzz/lsan.supp;
#      docs/testing.md, "Fuzzing").
#
# New build trees use Ninja and a unity build (scripts/build_common.sh); each step prints its wall
# time and the end lists them all.
#
# Usage: bash scripts/test.sh        (build trees under build/; reruns are incremental)
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$ROOT"
JOBS=${JOBS:-$(nproc)}
source scripts/build_common.sh  # mrmha_configure: Ninja and a unity build for new build trees
start=$(date +%s)
last=$start
# Each step prints its wall time; the summary at the end lists them all.
timings=()
step_done() {
  local now
  now=$(date +%s)
  timings+=("$(printf '%-44s %5d s' "$1" $((now - last)))")
  last=$now
}
step() { printf '\n==== %s ====\n' "$*"; }

bash scripts/setup.sh
step_done "setup (Debian packages)"

step "1/5 Release build (-Werror) and the whole suite"
mrmha_configure build/release -DCMAKE_BUILD_TYPE=Release -DMRMHA_WERROR=ON
cmake --build build/release -j"$JOBS"
step_done "1 Release build"
# Every 4th problem of the Moving AI sweeps (MRMHA_SCEN_STRIDE=4): every map and length bucket (2-3 of each
# bucket's 10 problems); at every 2nd they were 66 of the 179 CPU-s of this step (2026-12-25).
# `ctest --test-dir build/release` alone runs all.
MRMHA_SCEN_STRIDE=4 ctest --test-dir build/release -j"$JOBS" --output-on-failure --timeout 900
step_done "1 Release tests"

step "2/5 Formatting (clang-format)"
bash scripts/lint.sh build/release
step_done "2 formatting"

step "3/5 Installed package consumer"
bash scripts/consumer_check.sh build/release
step_done "3 installed package consumer"

step "4/5 AddressSanitizer + UndefinedBehaviorSanitizer"
# Sanitizer builds at -O1 -g1 (the sanitizers' recommended level; half the compile time of -O2 -g,
# measured 28.6 s -> 12.7 s on representations/multirep/src/multi_graph.cpp).
SAN_FLAGS=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG")
# UBSan runs every check of -fsanitize=undefined except `null`, `alignment` and `vptr`: a null
# dereference is an ASan report already, and the first two cost a third of the build (measured with
# g++ 12: robot's unity TU 64 s -> 43 s, test_world 30 s -> 20 s); vptr (dynamic type of every member
# call and downcast) cost another 18 s of robot's 63 s TU; the one downcast the engine makes per edge
# (context_cast) is checked by dynamic_cast in sanitizer builds instead (MRMHA_CHECKED_CASTS; docs/testing.md, "CI time"). The test
# programs' own sources get no ASan stack instrumentation (MRMHA_ASAN_TEST_STACK, tests/CMakeLists.txt).
# The libraries and every test program but the threaded ones (those run in step 1 and under ThreadSanitizer
# in step 5), without the command-line tool (its parsers are fuzzed under ASan in step 6; its CLI tests run in
# step 1): docs/testing.md, "CI time".
mrmha_configure build/asan "${SAN_FLAGS[@]}" -DMRMHA_SANITIZER=address,undefined -DMRMHA_WERROR=ON \
  -DMRMHA_UBSAN_SKIP=null,alignment,vptr -DMRMHA_ASAN_TEST_STACK=OFF -DMRMHA_BUILD_BENCH=OFF -DMRMHA_BUILD_APPS=OFF
cmake --build build/asan -j"$JOBS" --target mrmha_unthreaded_tests
step_done "4 ASan+UBSan build"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 MRMHA_SCEN_STRIDE=20 \
  ctest --test-dir build/asan -LE threaded -j"$JOBS" --output-on-failure --timeout 900
step_done "4 ASan+UBSan tests"

step "5/5 ThreadSanitizer (instrumented libtbb), threaded tests"
TBB_TSAN_DIR=$(bash scripts/build_tbb_tsan.sh build/tsan | tail -n 1)
mrmha_configure build/tsan "${SAN_FLAGS[@]}" -DMRMHA_SANITIZER=thread -DMRMHA_WERROR=ON \
  -DTBB_DIR="$TBB_TSAN_DIR" -DMRMHA_BUILD_BENCH=OFF -DMRMHA_BUILD_APPS=OFF
cmake --build build/tsan -j"$JOBS" --target mrmha_threaded_tests
step_done "5 TSan build (libtbb and threaded tests)"
# The tests must load the instrumented libtbb, not Debian's.
for exe in build/tsan/tests/test_*; do
  [[ -x $exe ]] || continue
  # ldd's output is captured first: `ldd | grep -q` under pipefail fails at random (grep -q exits at
  # the first match and ldd dies of SIGPIPE).
  libs=$(ldd "$exe")
  if ! grep -q "$ROOT/build/tsan/tbb-tsan" <<<"$libs"; then
    echo "test.sh: $exe does not load the TSan-instrumented libtbb:" >&2
    grep tbb <<<"$libs" >&2 || true
    exit 1
  fi
done
TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 MRMHA_SCEN_STRIDE=20 \
  ctest --test-dir build/tsan -L threaded -j"$JOBS" --output-on-failure --timeout 900
step_done "5 TSan threaded tests"

step "+6 Fuzzing (libFuzzer, ASan + UBSan), 2 s per target"
# -O0: CI's runs are a short smoke test, and -O0 halves the clang build (robot's unity TU 40 s -> 23 s);
# long local campaigns configure -O1 (docs/testing.md, "Fuzzing").
CC=clang CXX=clang++ mrmha_configure build/fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O0 -g1 -DNDEBUG" -DMRMHA_SANITIZER=address,undefined \
  -DMRMHA_UBSAN_SKIP=null,alignment,vptr -DMRMHA_BUILD_FUZZERS=ON -DMRMHA_BUILD_TESTS=OFF -DMRMHA_BUILD_BENCH=OFF -DMRMHA_BUILD_APPS=OFF
cmake --build build/fuzz -j"$JOBS" --target mrmha_fuzzers
step_done "6 fuzz build (clang)"
JOBS=2 bash fuzz/run_fuzzers.sh build/fuzz 2
step_done "6 fuzzing (10 targets x 2 s, 2 at a time)"

printf '\nscripts/test.sh: wall time per step\n'
printf '  %s\n' "${timings[@]}"
printf '\nscripts/test.sh: all steps passed in %d s\n' $(($(date +%s) - start))
