#!/usr/bin/env bash
# Fails on an include that reaches up the layers. The build enforces the same through include roots
# (CMakeLists.txt: a layer sees only the headers of the layers it links); this check also catches what
# slips past the roots: a relative "../" include, or a header outside any layer's folder.
#
#   tools/check_layers.sh          prints each offending line (file:line: text) and exits 1, or exits 0
#
# The table below is the link graph of CMakeLists.txt, transitively closed; keep the two alike. One entry
# is narrower than its links: render links io (and through it device), but includes no device/ header, so
# that it draws from what the results files hold only.
set -euo pipefail
cd "$(dirname "$0")/.."
declare -A folder=([stats]=src/stats [core]=src/core [device]=src/device [io]=src/io [run]=src/run
                   [verify]=src/verify [experiments]=src/experiments [render]=render [app]=src/app)
declare -A sees=(
  [stats]="stats"
  [core]="core"
  [device]="device core stats"
  [io]="io device core stats"
  [run]="run io device core stats"
  [verify]="verify core"
  [experiments]="experiments run io device core stats verify"
  [render]="render io core stats"
  [app]="app experiments render run io device core stats verify"
)
status=0
for layer in "${!folder[@]}"; do
  allowed=" ${sees[$layer]} "
  while IFS= read -r hit; do
    file=${hit%%:*}; rest=${hit#*:}; line=${rest%%:*}; text=${rest#*:}
    target=$(sed -E 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"([^"]*)".*/\1/' <<<"$text")
    case "$target" in
      ../*|*/../*)
        echo "$file:$line: $text   <- a relative path around the layers; include \"<layer>/<file>.h\""; status=1; continue ;;
      */*) top=${target%%/*} ;;
      *) continue ;;   # a file beside this one, in the same layer
    esac
    if [[ -z "${sees[$top]+x}" ]]; then
      echo "$file:$line: $text   <- '$top' is no layer (${!folder[*]})"; status=1
    elif [[ "$allowed" != *" $top "* ]]; then
      echo "$file:$line: $text   <- $layer may include only: ${sees[$layer]}"; status=1
    fi
  done < <(grep -rnE '^[[:space:]]*#[[:space:]]*include[[:space:]]*"' "${folder[$layer]}" --include='*.h' --include='*.cpp' || true)
done
exit $status
