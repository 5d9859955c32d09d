#!/usr/bin/env bash
# How two MPI ranks share an uneven ensemble: one long run and four short ones of the default scene
# (simulation.duration 1.6 s and 0.40-0.43 s), `--jobs 1` on each of 2 ranks, on this machine.
#
#   bench/run_mpi_queue_bench.sh NEW_SPUDSIM [OLD_SPUDSIM]
#
# A sweep of 5 runs under `mpirun -np 2`, RUNS times (3) for each binary, alternating; prints each wall
# time and the medians and their ratio old/new. With static round robin rank 0 ran runs 0, 2, 4 (1.6 +
# 0.41 + 0.43 s simulated) while rank 1 ran 1 and 3; with rank 0's queue the long run's rank takes nothing
# else while the other takes the four short ones. Both write the same runs byte for byte (checked on the
# checkpoints of the first repetition). Environment: RUNS (3), SCENE (scenes/default.yaml).
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
NEW=${1:?usage: $0 NEW_SPUDSIM [OLD_SPUDSIM]}
OLD=${2:-}
RUNS=${RUNS:-3}
SCENE=${SCENE:-$ROOT/scenes/default.yaml}
WORK=$(mktemp -d /tmp/mpi_queue_bench.XXXXXX)
trap 'rm -rf "$WORK"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1

one() {   # $1 = binary, $2 = output folder; prints the wall seconds
  local t0 t1
  t0=$(date +%s.%N)
  mpirun -np 2 "$1" sweep "$SCENE" --param simulation.duration --values 1.6,0.40,0.41,0.42,0.43 \
    --replicates 1 --jobs 1 --out "$2" >"$2.log" 2>&1 || { cat "$2.log" >&2; exit 1; }
  t1=$(date +%s.%N)
  echo "$t1 - $t0" | bc -l
}

median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }

: >"$WORK/new.txt"
: >"$WORK/old.txt"
for i in $(seq 1 "$RUNS"); do
  if [ -n "$OLD" ]; then
    t=$(one "$OLD" "$WORK/old$i"); echo "run $i old: $t s"; echo "$t" >>"$WORK/old.txt"
  fi
  t=$(one "$NEW" "$WORK/new$i"); echo "run $i new: $t s"; echo "$t" >>"$WORK/new.txt"
done
if [ -n "$OLD" ]; then
  for f in "$WORK"/old1/*/seed*/checkpoint.bin; do
    cmp -s "$f" "${f/old1/new1}" || { echo "differs: $f" >&2; exit 1; }
  done
  echo "checkpoints of repetition 1: identical"
fi
new_median=$(median <"$WORK/new.txt")
echo "new: median $new_median s of $RUNS"
if [ -n "$OLD" ]; then
  old_median=$(median <"$WORK/old.txt")
  echo "old: median $old_median s of $RUNS"
  echo "old / new: $(echo "$old_median / $new_median" | bc -l | cut -c1-5)"
fi
