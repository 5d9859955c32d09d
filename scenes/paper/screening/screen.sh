#!/bin/bash
# Screening runs of device variants (issue #17): each line of VARIANTS is one 20 s run of
# device_variant.yaml (or of $SCENE), "NAME --set key=value ...", e.g.
#   steep_floor_r1 --set simulation.seed=1 --set device.layout.floor_slope_deg=35 --set fill[0].over_parts=true
# Lines starting with '#' are skipped. Runs go JOBS at a time (default: the cores), one thread each, into
# OUT/NAME/. Resumable: a run whose summary.json exists is not run again, so an interrupted screening
# continues where it stopped. At the end, summarise.py prints one line per run and the means per variant
# (NAME without its _rN suffix).
#   scenes/paper/screening/screen.sh scenes/paper/screening/session_2026_12_20.txt out/screening
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
variants="${1:?usage: screen.sh VARIANTS OUT [SPUDSIM]}"
out="${2:?usage: screen.sh VARIANTS OUT [SPUDSIM]}"
spudsim="${3:-$here/../../../build/spudsim}"
jobs="${JOBS:-$(nproc)}"
scene="${SCENE:-$here/device_variant.yaml}"
[ -x "$spudsim" ] || { echo "screen.sh: no spudsim at $spudsim (build it, or give its path)" >&2; exit 2; }
mkdir -p "$out"
run_one() {
  local name="$1"; shift
  [ -f "$out/$name/summary.json" ] && return 0
  mkdir -p "$out/$name"
  if ! "$spudsim" run "$scene" --threads 1 --quiet --out "$out/$name" "$@" > "$out/$name/log.txt" 2>&1; then
    echo "screen.sh: $name failed: $(grep -m1 '^error: ' "$out/$name/log.txt" || tail -1 "$out/$name/log.txt")" >&2
  fi
}
export -f run_one; export out spudsim here scene
grep -v -e '^#' -e '^[[:space:]]*$' "$variants" | sed 's/[[:space:]]*$//' |
  xargs -P "$jobs" -L 1 bash -c 'run_one "$@"' _ || true
python3 "$here/summarise.py" "$out"
