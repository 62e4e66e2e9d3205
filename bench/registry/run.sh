#!/usr/bin/env bash
# The state-registry design measured on the industrial plans (docs/engine.md, "State registry").
#
# Copies the source tree twice into WORK_DIR (default /tmp/mrmha_registry_bench): "mutex" as it is
# (engine/include/mrmha/engine/concurrent_state_registry.h: one shared_mutex) and "tbb" with that
# header replaced by an alias of bench::TbbStateRegistry (bench/registry/tbb_state_registry.h:
# lock-free lookups). Builds bench_industrial
# in both (Release), then runs both on the same seeded starts, alternating, at each thread count, and
# prints the summed planning time (plan_seconds: the searches, not the route fields) with the ratio
# tbb / mutex, and whether the two gave the same plans (status, cost, expansions at threads = 1).
#
# Usage: bash bench/registry/run.sh [WORK_DIR]     (STARTS=20 THREADS="1 2" REPEAT=2 by default)
# Run it on a quiet machine: the ratio is only meaningful with nothing else running.
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
WORK=${1:-/tmp/mrmha_registry_bench}
STARTS=${STARTS:-20}
THREADS=${THREADS:-"1 2"}
REPEAT=${REPEAT:-2}
source "$ROOT/scripts/build_common.sh"
mkdir -p "$WORK"
for v in mutex tbb; do
  if [[ ! -d $WORK/$v ]]; then
    mkdir -p "$WORK/$v"
    (cd "$ROOT" && tar --exclude=./build --exclude=./.git -cf - .) | tar -xf - -C "$WORK/$v"
    if [[ $v == tbb ]]; then  # the engine's registry becomes an alias of the TBB design
      cp "$ROOT/bench/registry/tbb_state_registry.h" "$WORK/$v/engine/include/mrmha/engine/"
      cat > "$WORK/$v/engine/include/mrmha/engine/concurrent_state_registry.h" <<'H'
#pragma once
#include <shared_mutex>  // what the replaced header included, for its users
#include <unordered_map>
#include <vector>
#include "mrmha/engine/tbb_state_registry.h"
namespace mrmha {
template <class Packed, class Hash = std::hash<Packed>, class Equal = std::equal_to<Packed>>
using ConcurrentStateRegistry = bench::TbbStateRegistry<Packed, Hash, Equal>;
}  // namespace mrmha
H
    fi
  fi
  (cd "$WORK/$v" && mrmha_configure build -DCMAKE_BUILD_TYPE=Release -DMRMHA_BUILD_TESTS=OFF &&
    cmake --build build --target bench_industrial >/dev/null)
done
sum_plan_seconds() {  # CSV column plan_seconds, summed over the rows
  python3 -c 'import csv,sys; r=list(csv.DictReader(open(sys.argv[1]))); print("%.3f" % sum(float(x["plan_seconds"]) for x in r))' "$1"
}
for t in $THREADS; do
  for ((k = 1; k <= REPEAT; ++k)); do
    for v in mutex tbb; do
      (cd "$WORK/$v" && build/bench/bench_industrial --starts "$STARTS" --seed 1 --threads "$t" \
        --csv "$WORK/$v.t$t.r$k.csv" >/dev/null 2>&1)
    done
    m=$(sum_plan_seconds "$WORK/mutex.t$t.r$k.csv")
    b=$(sum_plan_seconds "$WORK/tbb.t$t.r$k.csv")
    printf 'threads %s run %d: mutex %s s, tbb %s s, tbb/mutex %s\n' "$t" "$k" "$m" "$b" \
      "$(python3 -c "print('%.3f' % ($b / $m))")"
  done
done
python3 - "$WORK" <<'PY'
import csv, sys
w = sys.argv[1]
key = lambda r: (r["start"], r["goal"], r["planner"], r["status"], r["cost"], r["expansions"])
a = [key(r) for r in csv.DictReader(open(f"{w}/mutex.t1.r1.csv"))]
b = [key(r) for r in csv.DictReader(open(f"{w}/tbb.t1.r1.csv"))]
print("threads 1: the same plans in both (status, cost, expansions):", "yes" if a == b else "NO")
PY
