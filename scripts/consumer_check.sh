#!/usr/bin/env bash
# Checks the installed CMake package: installs an already-built mrmha from
# BUILD_DIR into BUILD_DIR/install-tree, builds tests/consumer (a standalone
# project doing find_package(mrmha) + mrmha::mrmha) against that tree only,
# and runs it. Exits non-zero on any failure.
#
# Usage: bash scripts/consumer_check.sh BUILD_DIR
#
# The consumer is built with the compiler, build type and sanitizer
# (MRMHA_SANITIZER) of BUILD_DIR, so a sanitized static libmrmha_engine.a links.
set -euo pipefail

if (($# != 1)); then
  echo "usage: $0 BUILD_DIR" >&2
  exit 2
fi

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD=$(cd "$1" && pwd)
PREFIX=$BUILD/install-tree
CBUILD=$BUILD/consumer-build
LOG=$BUILD/consumer-check.log

say() { printf 'consumer_check: %s\n' "$*"; }
fail() {
  printf 'consumer_check: FAILED: %s\n' "$*" >&2
  if [[ ${SHOW_LOG:-1} == 1 && -s $LOG ]]; then
    echo "---- last lines of $LOG ----" >&2
    tail -n 60 "$LOG" >&2
  fi
  exit 1
}
# Runs a command with its output in $LOG; on failure shows the log and stops.
run() {
  echo "+ $*" >>"$LOG"
  "$@" >>"$LOG" 2>&1 || fail "$*"
}

[[ -f $BUILD/CMakeCache.txt ]] || fail "$BUILD is not a configured CMake build directory (no CMakeCache.txt)"
: >"$LOG"

cache_get() {  # value of a CMakeCache.txt entry, empty when absent
  sed -n "s/^$1:[A-Z]*=//p" "$BUILD/CMakeCache.txt" | head -n 1
}
CXX_COMPILER=$(cache_get CMAKE_CXX_COMPILER)
BUILD_TYPE=$(cache_get CMAKE_BUILD_TYPE)
SANITIZER=$(cache_get MRMHA_SANITIZER)
BUILD_TYPE=${BUILD_TYPE:-Release}

# A fresh install tree, so headers or targets left from an older install cannot
# hide one that is missing now.
rm -rf "$PREFIX" "$CBUILD"
say "installing $BUILD into $PREFIX"
run cmake --install "$BUILD" --prefix "$PREFIX" --config "$BUILD_TYPE"

CONFIG_DIR=$(dirname "$(find "$PREFIX" -name mrmhaConfig.cmake -print -quit)")
[[ -f $CONFIG_DIR/mrmhaConfig.cmake ]] || fail "no mrmhaConfig.cmake under $PREFIX"
[[ -f $CONFIG_DIR/mrmhaConfigVersion.cmake ]] || fail "no mrmhaConfigVersion.cmake in $CONFIG_DIR"
# The installed package must not point back into the source or build tree.
if grep -l -F -e "$ROOT/" -e "$BUILD/" "$CONFIG_DIR"/*.cmake >>"$LOG" 2>&1; then
  fail "the installed package files name the source or build tree (see $CONFIG_DIR)"
fi

args=(
  -S "$ROOT/tests/consumer" -B "$CBUILD"
  -DCMAKE_PREFIX_PATH="$PREFIX"
  -DCMAKE_BUILD_TYPE="$BUILD_TYPE"
  # Only the install tree: not the user package registry, which may name a build tree.
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
)
[[ -n $CXX_COMPILER ]] && args+=(-DCMAKE_CXX_COMPILER="$CXX_COMPILER")
if [[ -n $SANITIZER ]]; then
  args+=(-DCMAKE_CXX_FLAGS="-fsanitize=$SANITIZER -fno-omit-frame-pointer"
    -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=$SANITIZER")
fi
say "configuring tests/consumer against the install tree"
run cmake "${args[@]}"
found_dir=$(sed -n 's/^mrmha_DIR:[A-Z]*=//p' "$CBUILD/CMakeCache.txt")
[[ $(cd "$found_dir" && pwd) == "$(cd "$CONFIG_DIR" && pwd)" ]] ||
  fail "find_package(mrmha) found $found_dir, not the install tree's $CONFIG_DIR"

say "building tests/consumer"
run cmake --build "$CBUILD" --config "$BUILD_TYPE" -j "$(nproc 2>/dev/null || echo 2)"

exe=$(find "$CBUILD" -type f -name mrmha_consumer -perm -u+x -print -quit)
[[ -n $exe ]] || fail "mrmha_consumer was not built"
say "running $exe"
if ! timeout 120 "$exe"; then
  SHOW_LOG=0 fail "mrmha_consumer exited non-zero (its output is above; install/build log: $LOG)"
fi
say "OK"
