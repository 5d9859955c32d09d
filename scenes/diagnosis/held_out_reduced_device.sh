#!/usr/bin/env bash
# "How far the gap shrinks" on a condition the fit never saw, on the reduced device (docs/diagnosis.md,
# "Held out on the reduced device"). The reduced device is the paper's baseline with a bed of 150 potatoes
# and 5 s runs, as in the end-to-end test.
#   1. synthetic-bench: chain vibration of 6 mm at 20 Hz withheld, at chain speeds 0.45 and 0.6 m/s, 4 bench
#      runs each with stage counts (hidden seed 99; the diagnosis never sees it).
#   2. diagnose: base model, chain vibration 9 mm and soil adhesion 30000 J/m^3, 4 seeds each, at both
#      conditions; the magnitudes are fitted on `slow` alone and the gap is checked on `fast`.
# 32 runs of the executable; OUT defaults to out/held_out_reduced_device.
set -euo pipefail
cd "$(dirname "$0")/../.."
out="${1:-out/held_out_reduced_device}"
reduced=(--set 'fill[0].count=150' --set simulation.duration=5)
mkdir -p "$out"
./build/spudsim synthetic-bench --scene scenes/paper/baseline.yaml --out "$out/bench.yaml" \
  --conditions slow=0.45,fast=0.6 --effect chain_vibration=0.006 --runs 4 --seed 99 --stages "${reduced[@]}"
./build/spudsim diagnose --measured "$out/bench.yaml" --scene scenes/paper/baseline.yaml \
  --effects chain_vibration,soil_adhesion --magnitudes chain_vibration=0.009 --magnitudes soil_adhesion=30000 \
  --replicates 4 --hold-out fast "${reduced[@]}" --out "$out/diagnosis"
