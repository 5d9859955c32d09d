#!/usr/bin/env bash
# Fingerprints of spudsim's behaviour, for refactors that must not change it: the heap bench's state hash,
# and for a 2 s run of the paper's device, the default scene and a restart from the committed filled box,
# the checkpoint bytes, summary.json (less its timing fields) and every dataset of results.h5 (h5dump,
# less the attributes that record wall time or the program's version).
#
#   tools/behaviour_fingerprint.sh [BUILD_DIR] > before.txt     # then again after the change, and diff
#
# Needs h5dump (Debian hdf5-tools). Takes about a minute on one core.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=${1:-$ROOT/build}
WORK=$(mktemp -d /tmp/fingerprint.XXXXXX)
trap 'rm -rf "$WORK"' EXIT
command -v h5dump >/dev/null || { echo "needs h5dump (apt-get install hdf5-tools)" >&2; exit 1; }

echo "heap bench state hash: $("$BUILD/spudsim_bench" heap --json | grep -o '"state_hash": "[0-9a-f]*"')"

fingerprint_run() {   # $1 = label, then the arguments of `spudsim run`
  local label=$1; shift
  "$BUILD/spudsim" run "$@" --out "$WORK/$label" --quiet >/dev/null 2>&1
  local d="$WORK/$label"
  echo "$label checkpoint.bin: $(sha256sum < "$d/checkpoint.bin" | cut -c1-16)"
  if [ -f "$d/summary.json" ]; then
    # Less what measures the machine, not the run (wall and stage times, the version), and the blow-up
    # guard's extremes and the strays count (added later; they describe the same run).
    echo "$label summary.json: $(python3 -c '
import json, sys
j = json.load(open(sys.argv[1]))
for k in ("wall_time_s", "stage_seconds", "spudsim_version", "guard", "strays"): j.pop(k, None)
print(json.dumps(j, sort_keys=True))' "$d/summary.json" | sha256sum | cut -c1-16)"
  fi
  # Every dataset's values, in name order; attributes excluded (they hold the version and wall times).
  echo "$label results.h5 datasets: $(h5dump -A 0 "$d/results.h5" | tail -n +2 | sha256sum | cut -c1-16)"
}
fingerprint_run device_2s "$ROOT/scenes/paper/baseline.yaml" --set simulation.duration=2
fingerprint_run default "$ROOT/scenes/default.yaml"
fingerprint_run restart_1p5s "$ROOT/scenes/paper/baseline.yaml" --restart "$ROOT/tests/data/baseline_filled_1s.bin" \
  --set simulation.duration=1.5
