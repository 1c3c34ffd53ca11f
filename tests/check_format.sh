#!/usr/bin/env bash
# Checks the tracked C++ sources (app, lighting, tests) against .clang-format without changing
# them: exits 1 naming the files clang-format would change. ctest runs it as `format` when
# clang-format is installed. Usage: tests/check_format.sh [SOURCE_DIR]; CLANG_FORMAT=... picks
# the binary. To apply the style:
#   git ls-files -z 'app/*.cpp' 'app/*.hpp' 'lighting/*.cpp' 'lighting/*.hpp' 'tests/*.cpp' 'tests/*.hpp' | xargs -0 clang-format -i
set -euo pipefail
cd "${1:-$(dirname "$0")/..}"
clang_format=${CLANG_FORMAT:-clang-format}

patterns=('app/*.cpp' 'app/*.hpp' 'lighting/*.cpp' 'lighting/*.hpp' 'tests/*.cpp' 'tests/*.hpp')
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -d '' files < <(git ls-files -z -- "${patterns[@]}")
else  # a source tree without git: the same folders, every file
  mapfile -d '' files < <(find app lighting tests -type f \( -name '*.cpp' -o -name '*.hpp' \) -print0 | sort -z)
fi
existing=()
for f in "${files[@]}"; do [[ -f "$f" ]] && existing+=("$f"); done  # not those deleted but not yet staged
files=("${existing[@]}")
((${#files[@]})) || { echo "check_format: no sources found in $PWD" >&2; exit 2; }

# One run over them all (a run a file is slow on a busy machine); its messages name the files.
status=0
report=$("$clang_format" --style=file --dry-run --Werror "${files[@]}" 2>&1) || status=$?
mapfile -t differ < <(sed -n 's/^\(.*\):[0-9]*:[0-9]*: error: code should be clang-formatted.*/\1/p' <<<"$report" | sort -u)
if ((status != 0 && ${#differ[@]} == 0)); then  # failed without naming a file: clang-format's own error
  printf '%s\n' "$report" | tail -20 >&2
  echo "check_format: $clang_format failed (status $status)" >&2
  exit 2
fi
if ((${#differ[@]})); then
  echo "check_format: ${#differ[@]} of ${#files[@]} files differ from .clang-format (clang-format -i FILE fixes one):"
  printf '  %s\n' "${differ[@]}"
  exit 1
fi
echo "check_format: ${#files[@]} files match .clang-format"
