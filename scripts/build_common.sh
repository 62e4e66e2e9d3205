# Sourced by scripts/run.sh and scripts/test.sh (not run on its own).
#
# mrmha_configure DIR [cmake arguments...]: configures the project in DIR. A new build directory gets
# the Ninja generator (Debian's ninja-build, installed by setup.sh; Make when it is missing) and a
# unity build (CMAKE_UNITY_BUILD: each target's sources compiled in batches of 8, which halves the
# compile time of a fresh clone; docs/testing.md, "CI time"). An existing build directory keeps the
# generator it was made with (CMake refuses to switch), so an older Make tree still works.
# When ccache is installed (Debian's ccache; setup.sh does not install it, since a fresh CI machine
# has no cache to reuse) every new tree compiles through it: a developer's second clone, or a
# rebuild after `rm -rf build`, then compiles mostly from the cache. MRMHA_CCACHE=0 turns it off.
mrmha_configure() {
  local dir=$1
  shift
  local generator=()
  if [[ ! -f $dir/CMakeCache.txt ]] && command -v ninja >/dev/null 2>&1; then
    generator=(-G Ninja)
  fi
  local launcher=()
  if [[ ! -f $dir/CMakeCache.txt && ${MRMHA_CCACHE:-1} != 0 ]] && command -v ccache >/dev/null 2>&1; then
    launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  fi
  cmake -S . -B "$dir" "${generator[@]}" "${launcher[@]}" -DCMAKE_UNITY_BUILD=ON "$@" >/dev/null
}
