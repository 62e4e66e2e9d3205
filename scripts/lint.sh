#!/usr/bin/env bash
# Lint the project's C++ sources.
#
#   bash scripts/lint.sh BUILD_DIR           clang-format check (fails on any formatting difference)
#   bash scripts/lint.sh BUILD_DIR --tidy    clang-tidy over the project's .cpp files in
#                                            BUILD_DIR/compile_commands.json (fails on any finding)
#   bash scripts/lint.sh BUILD_DIR --tidy FILE...   clang-tidy over the given files only
#
# Sources: *.h and *.cpp under engine world robot heuristics representations apps bench tests.
# To fix formatting: clang-format -i FILE (see .clang-format). Exit status: 0
# clean, 1 findings, 2 usage or setup error.
# Environment: CLANG_FORMAT, CLANG_TIDY (tool names), LINT_JOBS (parallel clang-tidy runs).
set -euo pipefail

usage() {
  sed -n '3,8p' "$0" | sed 's/^# \{0,1\}//' >&2
  exit 2
}
(($# >= 1)) || usage
BUILD_ARG=$1
shift
MODE=format
if (($# >= 1)); then
  case $1 in
    --tidy) MODE=tidy; shift ;;
    --format) shift ;;
    *) usage ;;
  esac
fi

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$ROOT"
DIRS=(engine world robot heuristics representations apps bench tests)

pick_tool() {  # first of the candidates that exists
  local c
  for c in "$@"; do
    if command -v "$c" >/dev/null 2>&1; then
      echo "$c"
      return 0
    fi
  done
  return 1
}

# All project sources, relative to ROOT, sorted, NUL-free names assumed.
list_sources() {
  local existing=() d
  for d in "${DIRS[@]}"; do [[ -d $d ]] && existing+=("$d"); done
  ((${#existing[@]} > 0)) || return 0
  find "${existing[@]}" -type f \( -name '*.h' -o -name '*.cpp' \) -print | LC_ALL=C sort
}

if [[ $MODE == format ]]; then
  CF=${CLANG_FORMAT:-$(pick_tool clang-format clang-format-14)} || {
    echo "lint.sh: clang-format not found (bash scripts/setup.sh installs it)" >&2
    exit 2
  }
  mapfile -t files < <(list_sources)
  if ((${#files[@]} == 0)); then
    echo "lint.sh: no sources found" >&2
    exit 2
  fi
  # One clang-format run over all files; its diagnostics name the files that differ.
  err=$(mktemp)
  trap 'rm -f "$err"' EXIT
  if "$CF" --style=file --dry-run --Werror "${files[@]}" 2>"$err"; then
    bad=()
  else
    mapfile -t bad < <(sed -n -E 's/^(.+):[0-9]+:[0-9]+: (error|warning): .*/\1/p' "$err" | LC_ALL=C sort -u)
    if ((${#bad[@]} == 0)); then  # clang-format failed for another reason
      cat "$err" >&2
      exit 2
    fi
  fi
  if ((${#bad[@]} > 0)); then
    for f in "${bad[@]}"; do
      echo "lint.sh: needs formatting: $f" >&2
      "$CF" --style=file "$f" | diff -u --label "$f" --label "$f (clang-format)" "$f" - | head -n 40 >&2 || true
    done
    echo "lint.sh: ${#bad[@]} of ${#files[@]} files are not clang-formatted (fix: clang-format -i FILE)" >&2
    exit 1
  fi
  echo "lint.sh: clang-format: ${#files[@]} files clean"
  exit 0
fi

# --- clang-tidy mode ---
[[ -d $BUILD_ARG ]] || { echo "lint.sh: no build directory $BUILD_ARG" >&2; exit 2; }
BUILD=$(cd "$BUILD_ARG" && pwd)
DB=$BUILD/compile_commands.json
[[ -f $DB ]] || {
  echo "lint.sh: $DB is missing (configure with CMAKE_EXPORT_COMPILE_COMMANDS=ON, which the project sets)" >&2
  exit 2
}
CT=${CLANG_TIDY:-$(pick_tool clang-tidy clang-tidy-14)} || {
  echo "lint.sh: clang-tidy not found (bash scripts/setup.sh installs it)" >&2
  exit 2
}
command -v python3 >/dev/null || { echo "lint.sh: python3 is needed to read $DB" >&2; exit 2; }

if (($# > 0)); then
  files=()
  for f in "$@"; do files+=("$(cd "$(dirname "$f")" && pwd)/$(basename "$f")"); done
else
  # The project's translation units in the compilation database: under ROOT,
  # in one of DIRS, not in a build tree inside ROOT.
  mapfile -t files < <(python3 - "$DB" "$ROOT" "$BUILD" "${DIRS[@]}" <<'PY'
import json, os, sys
db, root, build, dirs = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
seen = set()
for entry in json.load(open(db)):
    path = os.path.normpath(os.path.join(entry.get("directory", ""), entry["file"]))
    rel = os.path.relpath(path, root)
    if rel.startswith("..") or path.startswith(build + os.sep):
        continue
    if rel.split(os.sep, 1)[0] in dirs and path.endswith(".cpp") and path not in seen:
        seen.add(path)
        print(path)
PY
  )
fi
if ((${#files[@]} == 0)); then
  echo "lint.sh: no project .cpp files in $DB" >&2
  exit 2
fi

JOBS=${LINT_JOBS:-$(nproc 2>/dev/null || echo 2)}
LOG=$(mktemp)
trap 'rm -f "$LOG"' EXIT
echo "lint.sh: clang-tidy on ${#files[@]} files ($JOBS parallel) with $ROOT/.clang-tidy"
# --warnings-as-errors='*' makes any finding a non-zero exit of that clang-tidy run.
status=0
printf '%s\0' "${files[@]}" |
  xargs -0 -n 1 -P "$JOBS" "$CT" -p "$BUILD" --quiet --warnings-as-errors='*' >"$LOG" 2>&1 || status=$?
# Drop clang-tidy's "N warnings generated" chatter; keep the findings.
grep -v -E '^[0-9]+ warnings? (and [0-9]+ errors? )?generated\.$|^Suppressed [0-9]+ warnings|^Use -header-filter=' "$LOG" || true
if ((status != 0)); then
  n=$(grep -c -E ': (warning|error): ' "$LOG" || true)
  echo "lint.sh: clang-tidy reported findings ($n lines with warning/error)" >&2
  exit 1
fi
echo "lint.sh: clang-tidy: ${#files[@]} files clean"
