#!/usr/bin/env bash
# The whole test suite, exactly as CI runs it (.ci/run calls this script):
#   1. Release build with warnings as errors; every test (ctest).
#   2. Formatting check (clang-format) of every project source.
#   3. The installed CMake package: a consumer project builds and plans against it.
#   4. AddressSanitizer + UndefinedBehaviorSanitizer build; every test, with the
#      two big Moving AI scenarios thinned to every 10th problem (time budget).
#   5. ThreadSanitizer: libtbb rebuilt with TSan from Debian's own source
#      package (docs/threading.md says why), the threaded tests built with
#      -fsanitize=thread against it and run with halt_on_error; no suppressions.
#   6. Fuzzing: the libFuzzer targets of fuzz/ (clang, ASan + UBSan) built in
#      build/fuzz and run 15 s each, two at a time (9 targets: about 75 s of
#      fuzzing after the build); any crash, leak, sanitizer report, OOM or slow
#      input fails (docs/testing.md, "Fuzzing").
#
# Usage: bash scripts/test.sh        (build trees under build/; reruns are incremental)
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$ROOT"
JOBS=${JOBS:-$(nproc)}
step() { printf '\n==== %s ====\n' "$*"; }
start=$(date +%s)

bash scripts/setup.sh

step "1/5 Release build (-Werror) and the whole suite"
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release -DMRMHA_WERROR=ON >/dev/null
cmake --build build/release -j"$JOBS"
ctest --test-dir build/release -j"$JOBS" --output-on-failure --timeout 900

step "2/5 Formatting (clang-format)"
bash scripts/lint.sh build/release

step "3/5 Installed package consumer"
bash scripts/consumer_check.sh build/release

step "4/5 AddressSanitizer + UndefinedBehaviorSanitizer"
# Sanitizer builds at -O1 -g1 (the sanitizers' recommended level; half the compile time of -O2 -g,
# measured 28.6 s -> 12.7 s on representations/multirep/src/multi_graph.cpp).
SAN_FLAGS=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG")
cmake -S . -B build/asan "${SAN_FLAGS[@]}" -DMRMHA_SANITIZER=address,undefined -DMRMHA_WERROR=ON \
  -DMRMHA_BUILD_BENCH=OFF >/dev/null
cmake --build build/asan -j"$JOBS"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 MRMHA_SCEN_STRIDE=10 \
  ctest --test-dir build/asan -j"$JOBS" --output-on-failure --timeout 900

step "5/5 ThreadSanitizer (instrumented libtbb), threaded tests"
TBB_TSAN_DIR=$(bash scripts/build_tbb_tsan.sh build/tsan | tail -n 1)
cmake -S . -B build/tsan "${SAN_FLAGS[@]}" -DMRMHA_SANITIZER=thread -DMRMHA_WERROR=ON \
  -DTBB_DIR="$TBB_TSAN_DIR" -DMRMHA_BUILD_BENCH=OFF -DMRMHA_BUILD_APPS=OFF >/dev/null
cmake --build build/tsan -j"$JOBS" --target mrmha_threaded_tests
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
TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 MRMHA_SCEN_STRIDE=10 \
  ctest --test-dir build/tsan -L threaded -j"$JOBS" --output-on-failure --timeout 900

step "+6 Fuzzing (libFuzzer, ASan + UBSan), 15 s per target"
CC=clang CXX=clang++ cmake -S . -B build/fuzz "${SAN_FLAGS[@]}" -DMRMHA_SANITIZER=address,undefined \
  -DMRMHA_BUILD_FUZZERS=ON -DMRMHA_BUILD_TESTS=OFF -DMRMHA_BUILD_BENCH=OFF -DMRMHA_BUILD_APPS=OFF >/dev/null
cmake --build build/fuzz -j"$JOBS" --target mrmha_fuzzers
JOBS=2 bash fuzz/run_fuzzers.sh build/fuzz 15

printf '\nscripts/test.sh: all steps passed in %d s\n' $(($(date +%s) - start))
