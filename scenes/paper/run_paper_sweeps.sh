#!/usr/bin/env bash
# The paper's two sweeps of the contact parameters between potatoes (scenes/paper/README.md):
#   RF 0.01 / 0.06 / 0.12 at SF 0.45, and SF 0.1 / 0.5 / 1.0 at RF 0.022,
# each level with REPLICATES runs, run in parallel on all cores.
#
#   run_paper_sweeps.sh [REPLICATES [DURATION]]
#
# Without DURATION: full 20 s runs, each replicate its own seed and fill. With DURATION (s, > 1): every run
# continues from the committed filled box (tests/data/baseline_filled_1s.bin, t = 1 s) to t = DURATION, its
# replicate draws made independent by restart_jitter (0.01 m/s kicks from its own seed): a shorter sweep of
# the first passages, into out/paper_{rf,sf}_sweep_from_fill.
set -euo pipefail
cd "$(dirname "$0")/../.."
replicates="${1:-5}"
duration="${2:-}"
suffix=""
restart=()
if [[ -n "$duration" ]]; then
  suffix="_from_fill"
  restart=(--restart tests/data/baseline_filled_1s.bin --set "simulation.duration=$duration"
           --set simulation.restart_jitter=0.01)
fi
./build/spudsim sweep scenes/paper/baseline.yaml --param 'interactions[0].rolling_friction' --values 0.01,0.06,0.12 \
  --set 'interactions[0].static_friction=0.45' --replicates "$replicates" "${restart[@]}" --out "out/paper_rf_sweep$suffix"
./build/spudsim sweep scenes/paper/baseline.yaml --param 'interactions[0].static_friction' --values 0.1,0.5,1.0 \
  --set 'interactions[0].rolling_friction=0.022' --replicates "$replicates" "${restart[@]}" --out "out/paper_sf_sweep$suffix"
