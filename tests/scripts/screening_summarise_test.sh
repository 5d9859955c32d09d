#!/bin/bash
# scenes/paper/screening/summarise.py on hand-made run folders: D, M1 and multiples from seeds_per_passage,
# the means per variant (NAME without _rN), and a run the blow-up guard stopped marked as such.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT
run() {  # NAME SEEDS_PER_PASSAGE LARGEST_OVERLAP_FRACTION [MISSES_BY_STAGE]
  mkdir -p "$dir/$1"
  cat > "$dir/$1/summary.json" <<JSON
{"seeds_per_passage": $2, ${4:-} "mean_picked_per_large_spoon": 2.0, "missing_per_32_after_collecting": 1.0,
 "missing_per_32_after_bridging": 3.0, "strays": 1, "impacts": {"max_energy_J": 0.9, "p95_max_energy_J": 0.5},
 "guard": {"largest_speed": 3.0, "largest_overlap_fraction": $3, "max_speed": 50.0, "max_overlap": 0.8}}
JSON
}
run steep_r1 "[1, 1, 0, 2]" 0.4 '"misses_by_stage": {"collecting": 0, "bridging": 0, "carrying": 0, "throwing": 1},'
run steep_r2 "[1, 1, 1, 1]" 0.8
out="$(python3 "$here/../../scenes/paper/screening/summarise.py" "$dir")"
echo "$out"
fail() { echo "FAILED: $1" >&2; exit 1; }
grep -Eq '^steep_r1 +4  +50\.00  +25\.00  +25\.00 ' <<<"$out" || fail "steep_r1: D 50, M1 25, multiples 25 of 4 passages"
grep -Eq '^steep_r2 +4 +100\.00 +0\.00 +0\.00 .* stopped$' <<<"$out" || fail "steep_r2: D 100 and stopped (overlap at the guard's limit)"
grep -q 'steep_r1.*stopped' <<<"$out" && fail "steep_r1 was not stopped"
# The miss of steep_r1 arose in throwing (mT 25 % of 4 passages); steep_r2 has no "misses_by_stage" (nan).
grep -Eq '^steep_r1 +4 .* +0\.00 +0\.00 +0\.00 +25\.00 +2\.00 ' <<<"$out" || fail "steep_r1: mC mB mK 0, mT 25, picks 2"
grep -Eq '^steep_r2 +4 .* +nan +nan +nan +nan +2\.00 ' <<<"$out" || fail "steep_r2: no misses_by_stage, nan"
grep -Eq '^steep +2 +75\.00 +12\.50 +12\.50 ' <<<"$out" || fail "the variant's means: D 75, M1 12.5, multiples 12.5"
echo "ok"
