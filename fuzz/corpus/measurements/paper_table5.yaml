# The paper's bench validation (Table 5: "Rate of metering single seed 97.57 %, rate of missing seed
# 2.43 %"), as a measurements file for `spudsim diagnose` (docs/diagnosis.md). The paper ran "five groups
# of 32 sampling points" at chain speed 0.6 m/s and gives only the rates, not the counts per group, and
# 97.57 % of 160 spoons is not a whole number of spoons (156.1): the nearest, 156 single and 4 missing
# (97.5 % and 2.5 %), are spread as evenly as they can be over the 5 groups, one miss in each of 4. How
# the misses really fell over the groups is unknown; the between-group dispersion these counts imply
# (none beyond binomial) is the most favourable to finding a gap.
conditions:
  - name: paper_bench
    chain_speed: 0.6           # m/s (the paper's runs)
    lot: washed
    runs:
      - counts: {missing: 1, single: 31, multiple: 0}
      - counts: {missing: 1, single: 31, multiple: 0}
      - counts: {missing: 1, single: 31, multiple: 0}
      - counts: {missing: 1, single: 31, multiple: 0}
      - counts: {missing: 0, single: 32, multiple: 0}
