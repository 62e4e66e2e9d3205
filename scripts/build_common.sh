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
# When LLVM's lld is installed (Debian's lld, which setup.sh installs) new trees link with it: a
# fuzz target linked in 0.55 s instead of 3.05 s with ld.bfd. MRMHA_LLD=0 turns it off.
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
  local linker=()
  if [[ ! -f $dir/CMakeCache.txt && ${MRMHA_LLD:-1} != 0 ]] && command -v ld.lld >/dev/null 2>&1; then
    linker=(-DCMAKE_EXE_LINKER_FLAGS=-fuse-ld=lld -DCMAKE_SHARED_LINKER_FLAGS=-fuse-ld=lld
            -DCMAKE_MODULE_LINKER_FLAGS=-fuse-ld=lld)
  fi
  cmake -S . -B "$dir" "${generator[@]}" "${launcher[@]}" "${linker[@]}" -DCMAKE_UNITY_BUILD=ON "$@" >/dev/null
}
