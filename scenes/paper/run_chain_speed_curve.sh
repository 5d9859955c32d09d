#!/usr/bin/env bash
# Issue #17 item 6: D, M1 and the multiple rate against chain speed over the paper's 0.26-0.64 m/s, full
# 20 s runs from an empty box, REPLICATES seeds per level, in parallel on all cores. The forward speed
# follows the chain (device.forward_speed_ratio, 2.17 in the paper's scenes). The literature's direction
# (Buitenwerf et al. 2006, cited by the paper): misses rise with chain speed.
#
#   run_chain_speed_curve.sh [SCENE [REPLICATES [OUT]]]
#
# Defaults: scenes/paper/candidate_leaning_run.yaml, 5, out/chain_speed_curve. Resumable as `spudsim
# sweep` is not: a rerun starts again, so give a new OUT. At the end it prints one line per level:
# mean D, M1 and multiples over the replicates, with their range (chain_speed_curve.py).
set -euo pipefail
cd "$(dirname "$0")/../.."
scene="${1:-scenes/paper/candidate_leaning_run.yaml}"
replicates="${2:-5}"
out="${3:-out/chain_speed_curve}"
./build/spudsim sweep "$scene" --param device.chain.speed --values 0.26,0.36,0.45,0.55,0.64 \
  --replicates "$replicates" --threads 1 --out "$out"
python3 scenes/paper/chain_speed_curve.py "$out/sweep.csv"
