#!/usr/bin/env bash
# Applies .clang-format to every C++ file of the project (src/, render/, tests/, bench/), in place.
#   tools/format.sh            reformat
#   tools/format.sh --check    list the files that differ and exit 1 (CI), change nothing
# Needs clang-format 14 (Debian: clang-format); another version may lay some lines out differently.
set -euo pipefail
cd "$(dirname "$0")/.."
FORMAT=${CLANG_FORMAT:-clang-format}
command -v "$FORMAT" >/dev/null || { echo "needs $FORMAT (apt-get install clang-format)" >&2; exit 1; }
mapfile -t files < <(git ls-files -- 'src/*.cpp' 'src/*.h' 'render/*.cpp' 'render/*.h' 'tests/*.cpp' 'tests/*.h' \
                                     'bench/*.cpp' 'bench/*.h')
if [ "${1:-}" = --check ]; then
  bad=0
  for f in "${files[@]}"; do
    if ! "$FORMAT" --style=file "$f" | cmp -s - "$f"; then echo "not formatted: $f"; bad=1; fi
  done
  [ $bad = 0 ] && echo "all ${#files[@]} files formatted" || echo "run tools/format.sh"
  exit $bad
fi
"$FORMAT" --style=file -i "${files[@]}"
echo "formatted ${#files[@]} files"
