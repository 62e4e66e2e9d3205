#!/usr/bin/env bash
# Build a ThreadSanitizer-instrumented libtbb from Debian's own onetbb source package
# (why and how: shared/design/TSAN.md; Debian's prebuilt libtbb gives false TSan reports).
#
# Usage:   bash scripts/build_tbb_tsan.sh BUILD_DIR
#          TBB_DIR=$(bash scripts/build_tbb_tsan.sh build-tsan | tail -1)
#          cmake -S . -B build-tsan -DMRMHA_SANITIZER=thread -DTBB_DIR="$TBB_DIR"
#
# Everything lives under BUILD_DIR/tbb-tsan: private apt lists, source package, build tree and the
# install tree (BUILD_DIR/tbb-tsan/install, config in install/lib/cmake/TBB). The system's apt
# configuration is only read, never changed: its configured sources are reused as deb-src sources,
# so no host is named here. apt-get update on the system lists runs only if a tool must be installed.
#
# Environment:
#   CXX                 compiler to build libtbb with; must be the one that builds the tests
#                       (g++ and clang TSan runtimes cannot be mixed). Default: c++
#   TBB_TSAN_VERSION    onetbb source version to build. Default: the version of the installed
#                       libtbb12 (so headers and library match the system's), else the newest offered
#   TBB_TSAN_JOBS       parallel build jobs (default: nproc)
#   TBB_TSAN_APT_ETC    apt configuration folder to read sources from (default: /etc/apt; for tests)
#
# Progress goes to stderr; the last line on stdout is the directory to pass as TBB_DIR.
# Cached and idempotent: when the install exists and its stamp (requested source version, compiler,
# recipe revision) matches, it prints TBB_DIR and exits at once, without touching the network.
set -euo pipefail

log() { printf '[build_tbb_tsan] %s\n' "$*" >&2; }
die() { log "error: $*"; exit 1; }

[[ $# -eq 1 ]] || die "usage: $0 BUILD_DIR"
mkdir -p "$1/tbb-tsan"
BUILD_DIR=$(cd "$1" && pwd)
S=$BUILD_DIR/tbb-tsan
INSTALL=$S/install
STAMP=$INSTALL/.mrmha-tsan-stamp
RECIPE_REV=2   # bump whenever the cmake flags below change: forces a rebuild
APT_ETC=${TBB_TSAN_APT_ETC:-/etc/apt}

# One build at a time per BUILD_DIR.
exec 9>"$S/.lock"
flock 9

# ---- compiler ---------------------------------------------------------------------------------
CXX_IN=${CXX:-c++}
CXX_PATH=$(command -v "$CXX_IN") || die "compiler '$CXX_IN' not found (set CXX)"
CXX_REAL=$(readlink -f "$CXX_PATH")
# Query through the real path so that c++, g++ and g++-12 give the same identity.
CXX_VERSION=$("$CXX_REAL" --version | head -n1)

# ---- which source version ---------------------------------------------------------------------
installed_src_version() {
  local p v
  for p in libtbb12 libtbb-dev; do
    v=$(dpkg-query -W -f='${db:Status-Status} ${source:Version}\n' "$p" 2>/dev/null \
          | awk '$1=="installed"{print $2}') || true
    if [[ -n $v ]]; then printf '%s\n' "$v"; return 0; fi
  done
}
WANT_VERSION=${TBB_TSAN_VERSION:-$(installed_src_version || true)}

stamp_key() {
  printf 'requested onetbb %s\ncompiler %s | %s\nrecipe %s\n' \
    "${WANT_VERSION:-newest}" "$CXX_REAL" "$CXX_VERSION" "$RECIPE_REV"
}
find_tbb_dir() {
  local cfg
  cfg=$(find "$INSTALL" \( -name TBBConfig.cmake -o -name tbb-config.cmake \) -print -quit 2>/dev/null || true)
  if [[ -n $cfg ]]; then dirname "$cfg"; fi
}

# ---- fast path: cached install ----------------------------------------------------------------
if [[ -f $STAMP ]]; then
  if [[ "$(head -n3 "$STAMP")" == "$(stamp_key)" ]]; then
    tbb_dir=$(find_tbb_dir)
    if [[ -n $tbb_dir ]] && compgen -G "$INSTALL/lib/libtbb.so.*" >/dev/null; then
      log "cached: $(sed -n 's/^built //p' "$STAMP") with '$CXX_VERSION' in $INSTALL"
      printf '%s\n' "$tbb_dir"
      exit 0
    fi
  fi
  log "stamp mismatch or incomplete install: rebuilding"
fi

T0=$(date +%s)

# ---- tools ------------------------------------------------------------------------------------
need_pkgs=()
command -v dpkg-source >/dev/null || need_pkgs+=(dpkg-dev)
command -v cmake >/dev/null || need_pkgs+=(cmake)
if ! command -v make >/dev/null && ! command -v ninja >/dev/null; then need_pkgs+=(make); fi
if ((${#need_pkgs[@]})); then
  [[ $(id -u) -eq 0 ]] || die "missing ${need_pkgs[*]}: install them, or run this script as root"
  log "installing ${need_pkgs[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update >&2 || log "apt-get update reported errors; trying the install anyway"
  apt-get install -y --no-install-recommends "${need_pkgs[@]}" >&2
  command -v dpkg-source >/dev/null || die "dpkg-source still missing after installing dpkg-dev"
fi

# ---- private apt setup: the machine's own sources, as deb-src ---------------------------------
mkdir -p "$S/lists/partial" "$S/parts" "$S/dl"
rm -f "$S/parts"/*
deb822_to_src() {  # every stanza becomes source-only; URIs, suites, keys and comments are kept
  sed -E 's/^[Tt]ypes:.*$/Types: deb-src/' "$1"
}
classic_to_src() {  # "deb [opts] uri suite comps" -> "deb-src [opts] uri suite comps"
  { grep -E '^[[:space:]]*deb(-src)?[[:space:]]' "$1" || true; } \
    | sed -E 's/^[[:space:]]*deb(-src)?[[:space:]]+/deb-src /' | sort -u
}
n_src=0
if [[ -f $APT_ETC/sources.list.d/debian.sources ]]; then
  deb822_to_src "$APT_ETC/sources.list.d/debian.sources" > "$S/parts/debian-src.sources"
  n_src=$((n_src + 1))
fi
if [[ -f $APT_ETC/sources.list ]] && grep -qE '^[[:space:]]*deb(-src)?[[:space:]]' "$APT_ETC/sources.list"; then
  classic_to_src "$APT_ETC/sources.list" > "$S/parts/classic-src.list"
  n_src=$((n_src + 1))
fi
if ((n_src == 0)); then  # neither standard file: use whatever sources.list.d holds
  for f in "$APT_ETC"/sources.list.d/*.sources; do
    [[ -f $f ]] || continue
    deb822_to_src "$f" > "$S/parts/$(basename "$f" .sources)-src.sources"; n_src=$((n_src + 1))
  done
  for f in "$APT_ETC"/sources.list.d/*.list; do
    [[ -f $f ]] || continue
    classic_to_src "$f" > "$S/parts/$(basename "$f" .list)-src.list"; n_src=$((n_src + 1))
  done
fi
((n_src > 0)) || die "no apt sources in $APT_ETC/sources.list or $APT_ETC/sources.list.d"
log "deb-src sources from: $(cd "$S/parts" && echo *)"
APT_O=(-o "Dir::Etc::SourceList=/dev/null" -o "Dir::Etc::SourceParts=$S/parts"
       -o "Dir::State::Lists=$S/lists")
# As root, apt would try to download as _apt into our folder, fail, warn, and download as root anyway.
[[ $(id -u) -ne 0 ]] || APT_O+=(-o "APT::Sandbox::User=root")

# ---- source package ---------------------------------------------------------------------------
dsc_version() { sed -n 's/^Version:[[:space:]]*//p' "$1" | head -n1; }
DSC=""
for f in "$S"/dl/onetbb_*.dsc; do
  [[ -f $f ]] || continue
  if [[ -z $WANT_VERSION || $(dsc_version "$f") == "$WANT_VERSION" ]]; then DSC=$f; fi
done
if [[ -z $DSC ]]; then
  log "updating private apt lists"
  apt-get "${APT_O[@]}" update >&2 || log "apt-get update reported errors; trying anyway"
  rm -rf "$S"/dl/onetbb_* "$S"/dl/onetbb-src-*
  if [[ -n $WANT_VERSION ]] \
     && (cd "$S/dl" && apt-get "${APT_O[@]}" source --download-only "onetbb=$WANT_VERSION" >&2); then
    :
  else
    [[ -z $WANT_VERSION ]] || log "onetbb=$WANT_VERSION is not offered: taking the newest onetbb source"
    (cd "$S/dl" && apt-get "${APT_O[@]}" source --download-only onetbb >&2) \
      || die "apt-get source onetbb failed (are the configured sources reachable?)"
  fi
  for f in "$S"/dl/onetbb_*.dsc; do DSC=$f; break; done
  [[ -f $DSC ]] || die "apt-get source left no onetbb_*.dsc in $S/dl"
fi
SRC_VERSION=$(dsc_version "$DSC")
log "onetbb source $SRC_VERSION"
SRC=$S/dl/onetbb-src-$SRC_VERSION   # next to the tarballs (dpkg-source links the orig tarball there)
if [[ ! -f $SRC/CMakeLists.txt ]]; then
  rm -rf "$SRC"
  (cd "$S/dl" && dpkg-source -x "$(basename "$DSC")" "$SRC" >&2)
fi

# ---- configure, build, install ----------------------------------------------------------------
BLD=$S/build
rm -rf "$BLD" "$INSTALL"
log "configuring with $CXX_PATH ($CXX_VERSION)"
# TBB_STRICT=OFF: g++ 12 warns -Wtsan on atomic_thread_fence, which TBB_STRICT turns into an error.
# No tbbmalloc (TSan must see every allocation) and no hwloc/tbbbind (not needed for tests).
# -O1 -g1, as the project's sanitizer trees (scripts/test.sh), and Ninja when it is installed: the
# whole script (apt lists, source, build) took 21 s instead of 26 s (-O2 -g, Make) on 2 cores.
GEN=()
command -v ninja >/dev/null 2>&1 && GEN=(-G Ninja)
cmake -S "$SRC" -B "$BLD" "${GEN[@]}" \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" \
  -DCMAKE_CXX_COMPILER="$CXX_PATH" \
  -DCMAKE_INSTALL_PREFIX="$INSTALL" \
  -DCMAKE_INSTALL_LIBDIR=lib \
  -DTBB_SANITIZE=thread \
  -DTBB_STRICT=OFF \
  -DTBB_TEST=OFF \
  -DTBB_EXAMPLES=OFF \
  -DTBBMALLOC_BUILD=OFF \
  -DTBBMALLOC_PROXY_BUILD=OFF \
  -DTBB_DISABLE_HWLOC_AUTOMATIC_SEARCH=ON \
  >&2
JOBS=${TBB_TSAN_JOBS:-$(nproc 2>/dev/null || echo 2)}
log "building target tbb (-j$JOBS)"
cmake --build "$BLD" -j"$JOBS" --target tbb >&2
log "installing into $INSTALL"
cmake --install "$BLD" >&2

TBB_DIR_OUT=$(find_tbb_dir)
[[ -n $TBB_DIR_OUT ]] || die "no TBBConfig.cmake under $INSTALL"
compgen -G "$INSTALL/lib/libtbb.so.*" >/dev/null || die "no libtbb.so.* under $INSTALL/lib"
{ stamp_key; printf 'built onetbb %s\n' "$SRC_VERSION"; } > "$STAMP"
log "built onetbb $SRC_VERSION in $(($(date +%s) - T0)) s"
printf '%s\n' "$TBB_DIR_OUT"
