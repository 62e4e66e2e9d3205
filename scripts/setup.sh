#!/usr/bin/env bash
# Installs the Debian 12 packages mrmha needs to build, test, benchmark and lint.
#
# Idempotent: every package is checked with dpkg-query first; only when one is
# missing does the script run `apt-get update` (once) and install the missing
# ones. When everything is present it is a fast no-op that prints nothing.
# Uses sudo only when not run as root. Progress goes to stderr.
#
# Usage: bash scripts/setup.sh
set -euo pipefail

# The one list of packages. Extend it here (later: libyaml-cpp-dev, liburdfdom-dev, ...).
PACKAGES=(
  build-essential     # g++, make, libc headers
  cmake
  ninja-build         # Ninja, the generator scripts/run.sh and scripts/test.sh use
  git
  libtbb-dev          # oneTBB: task_arena, task_group, concurrent containers (engine)
  libeigen3-dev       # Eigen: linear algebra (representations, heuristics)
  libfcl-dev          # FCL: collision checking (world/)
  libccd-dev          # libccd: GJK/EPA backend of FCL
  libgtest-dev        # GoogleTest (tests/)
  libgmock-dev        # GoogleMock (tests/)
  libbenchmark-dev    # Google Benchmark (bench/)
  libboost-graph-dev  # Boost.Graph: comparison peer in bench/ only
  clang-format        # scripts/lint.sh
  clang-tidy          # scripts/lint.sh --tidy
  dpkg-dev            # dpkg-source, for the TSan-instrumented libtbb recipe
  python3             # helper scripts
  libyaml-cpp-dev     # yaml-cpp: scene files and robot descriptions (world/, humanoid)
  liburdfdom-dev      # urdfdom: URDF robot models (robot/)
  libassimp-dev       # assimp: collision meshes of the robot (STL/DAE)
  dart-doc            # ships the Atlas v3 URDF and meshes (BSD-2), the default robot
  clang               # clang++ 14 for the libFuzzer targets (fuzz/, scripts/test.sh step 6)
  libclang-rt-14-dev  # libFuzzer and the sanitizer runtimes for clang (-fsanitize=fuzzer)
  lld                 # LLVM linker: every build tree links with it (scripts/build_common.sh)
  nlohmann-json3-dev  # nlohmann/json (header-only): `mrmha track` reads plan JSON (apps/plan_file.cpp)
  libjs-three         # three.js (MIT): inlined into the 3D viewer pages of `--html` (apps/viewer_html.cpp)
  chromium-headless-shell # headless Chromium: the viewer's browser test (tests/viewer/), test only
  libnlopt-cxx-dev    # NLopt (+ runtime libnlopt-cxx0): SLSQP of the macro-actions (representations/macro)
  libnlopt-cxx0       # NLopt's runtime library (libnlopt_cxx.so.0), named so a missing runtime is noticed
)

log() { printf 'setup.sh: %s\n' "$*" >&2; }

# Prints the packages of "$@" that dpkg does not report as fully installed.
# One dpkg-query call for the whole list keeps the no-op case fast.
missing_of() {
  local -A ok=()
  local name status
  while IFS=$'\t' read -r name status; do
    [[ "$status" == "installed" ]] && ok["${name%%:*}"]=1
  done < <(dpkg-query -W -f='${binary:Package}\t${db:Status-Status}\n' "$@" 2>/dev/null || true)
  for name in "$@"; do
    [[ -n "${ok[$name]:-}" ]] || printf '%s\n' "$name"
  done
}

mapfile -t missing < <(missing_of "${PACKAGES[@]}")

if ((${#missing[@]} == 0)); then
  exit 0
fi

SUDO=()
if [[ $(id -u) -ne 0 ]]; then
  if ! command -v sudo >/dev/null 2>&1; then
    log "not root and sudo is not available; cannot install: ${missing[*]}"
    exit 1
  fi
  SUDO=(sudo)
fi

log "missing packages: ${missing[*]}"
log "running apt-get update"
"${SUDO[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update >&2
log "installing: ${missing[*]}"
"${SUDO[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}" >&2

# Re-check, so a silently skipped package fails loudly here rather than later in cmake.
mapfile -t still_missing < <(missing_of "${missing[@]}")
if ((${#still_missing[@]} > 0)); then
  log "still not installed after apt-get: ${still_missing[*]}"
  exit 1
fi
log "installed: ${missing[*]}"
