#!/usr/bin/env bash
# Run the TSan probe built from tests/tsan_probe/CMakeLists.txt.
# Usage: bash tests/tsan_probe/run_probe.sh PROBE_BUILD_DIR [RUNS]
# Passes (exit 0) only if: both binaries resolve libtbb.so.12 to an instrumented library outside the
# system folders, and really map it at run time; the clean binary gives 0 TSan reports in each of
# RUNS runs (default 5); the planted binary is reported, in tsan_probe.cpp, in each of RUNS runs.
set -euo pipefail
B=${1:?usage: $0 PROBE_BUILD_DIR [RUNS]}
RUNS=${2:-5}
fail=0
bad() { echo "FAIL: $*" >&2; fail=1; }

tbb_lib=""
for v in clean planted; do
  exe=$B/tsan_probe_$v
  [[ -x $exe ]] || { echo "missing $exe" >&2; exit 1; }
  lib=$(ldd "$exe" | awk '$1=="libtbb.so.12"{print $3}')
  echo "$v: ldd: libtbb.so.12 => ${lib:-not found}"
  if [[ -z $lib || $lib == /usr/* || $lib == /lib/* ]]; then
    bad "$v does not resolve libtbb.so.12 to the instrumented libtbb"
  elif (($(nm -D --undefined-only "$lib" | grep -c '__tsan_') == 0)); then
    bad "$lib is not TSan-instrumented"
  fi
  tbb_lib=$lib
done

# run VARIANT: sets out, rc, n (number of TSan reports), loaded (libtbb mapped at run time)
run() {
  set +e
  out=$(TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1" "$B/tsan_probe_$1" 2>&1)
  rc=$?
  set -e
  n=$(grep -c '^WARNING: ThreadSanitizer' <<<"$out" || true)
  loaded=$(sed -n 's/^tsan_probe: libtbb loaded from //p' <<<"$out")
  if [[ $loaded != "$(dirname "$tbb_lib")"/* ]]; then
    bad "$1 mapped libtbb from '$loaded' at run time, not from $(dirname "$tbb_lib")"
  fi
}

clean_reports=0
for i in $(seq "$RUNS"); do
  run clean
  clean_reports=$((clean_reports + n))
  if ((i == 1)); then
    echo "clean: libtbb mapped at run time from $loaded"
    sed -n 's/^tsan_probe: ok; /clean: /p' <<<"$out"
  fi
  echo "clean run $i: exit $rc, $n report(s)"
  if ((rc != 0 || n != 0)); then bad "clean run $i"; printf '%s\n' "$out" | head -60 >&2; fi
done

planted_reports=0
for i in $(seq "$RUNS"); do
  run planted
  planted_reports=$((planted_reports + n))
  echo "planted run $i: exit $rc, $n report(s)"
  if ((i == 1)); then
    grep -E '^  (Write|Read|Previous)|#0 ' <<<"$out" | head -n4 | cut -c1-160 | sed 's/^/    /' || true
  fi
  if ((rc == 0 || n == 0)) || ! grep -q 'tsan_probe\.cpp:' <<<"$out"; then
    bad "planted race not reported in run $i"
  fi
done

echo "summary: clean: $clean_reports report(s) in $RUNS runs; planted: $planted_reports report(s) in $RUNS runs (halt_on_error=1)"
exit "$fail"
