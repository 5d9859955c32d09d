#pragma once
// The data of a sim-to-real gap diagnosis (issue #6), bench and simulation alike: per spoon passage the
// seeds the spoon holds after each stage of the device's stage table (device/metering_sensors.h),
//   I collecting, II bridging and clearing, III carrying, IV throwing (= seeds delivered at the outlet),
// grouped into runs (a bench group or a simulated replicate) and runs into test conditions.
//
// The statistical unit is the run, never the spoon: successive spoons of one run are correlated, so every
// test in diagnosis/ estimates its dispersion from the variation between runs.
//
// Tables. A diagnosis compares count tables. A "span" (from, to) is the step between two observed stages:
// rows are the seeds held after stage `from` (one row, "empty spoon", when from = kStart), columns the seeds
// held after stage `to`. Counts are capped: 0, 1, 2, 3+ after stages I-III, and 0, 1, 2+ at the outlet
// (missing / single / multiple, the metering indices D and M1 of the paper, Eqs 20-21). Seeds are only lost
// after collecting, so in a span with from >= I a cell with column > row is structurally zero.
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace spudsim {

constexpr int kStageCount = 4;        // I collecting, II bridging, III carrying, IV throwing
constexpr int kOutletStage = 3;       // stage IV: seeds delivered at the outlet
constexpr int kStart = -1;            // "before collecting": a span from kStart has one row
constexpr int kHeldStates = 4;        // 0, 1, 2, 3+ seeds after stages I-III
constexpr int kOutletCategories = 3;  // 0 (missing), 1 (single), 2+ (multiple) at the outlet

// "I collecting", "II bridging", "III carrying", "IV throwing".
const char* stage_name(int stage);
// A span's name: one stage ("II bridging") or a range ("II bridging - IV throwing").
std::string span_name(int from, int to);

struct PassageCounts {
  std::array<int, kStageCount> held{{-1, -1, -1, -1}};  // seeds after stages I..IV; -1: not observed
};

struct OutletCounts {
  long long missing = 0;   // passages delivering no seed (M1 = missing / total)
  long long single = 0;    // exactly one (D = single / total)
  long long multiple = 0;  // two or more
  long long total() const { return missing + single + multiple; }
};

struct OutletRates {
  double missing = 0.0, single = 0.0, multiple = 0.0;  // fractions (0-1), not percent
};

struct ZoneVelocity {
  double mean = 0.0, sd = 0.0;  // m/s
};

struct RunCounts {
  std::vector<PassageCounts> passages;        // in passage order; empty when only the totals are known
  OutletCounts totals;                        // used only when `passages` is empty
  std::vector<double> spacings;               // m, drop spacings on the ground (optional; secondary_measures.h)
  std::optional<ZoneVelocity> zone_velocity;  // of the population-activity zone over the run (optional)
  std::optional<double> theoretical_spacing;  // m, simulated runs: forward speed x assembly spacing / chain speed
};

// A test condition: one setting of the machine, with its runs.
enum class PotatoLot { unspecified, washed, with_soil };
struct ConditionData {
  std::string name;
  double chain_speed = 0.0;             // m/s
  std::optional<double> forward_speed;  // m/s
  std::optional<double> fill_level;     // potatoes in the seed box
  PotatoLot lot = PotatoLot::unspecified;
  std::vector<RunCounts> runs;
};

// Outlet category of a seed count (0 missing, 1 single, 2 multiple). Throws for a negative count.
int outlet_category(int seeds);
// Capped held state after stages I-III (0, 1, 2, 3+ -> 0..3).
inline int held_state(int seeds) { return seeds >= kHeldStates - 1 ? kHeldStates - 1 : seeds; }

// The run's outlet counts: from the passages (every held[IV] must be >= 0) or, without passages, the totals.
// Throws std::invalid_argument for a passage with an unobserved outlet count.
OutletCounts outlet_counts(const RunCounts& run);
OutletCounts sum_outlet_counts(const std::vector<RunCounts>& runs);
OutletRates outlet_rates(const OutletCounts& counts);  // fractions; throws for an empty count

// Checks what the measurements-file reader checks, for data built in code: counts >= -1, a stage count never
// larger than the previous observed one after stage I, an outlet count on every passage. "" when valid,
// else the first problem ("passage 12: stage III carrying holds 2 seeds, more than the 1 after II bridging").
std::string check_run(const RunCounts& run);

// Stages observed on every passage of every run (stage IV always: from the passages or the totals). Sorted.
std::vector<int> observed_stages(const std::vector<RunCounts>& runs);

// ---- count tables ----
struct CountTable {
  int rows = 0, cols = 0;
  std::vector<double> n;  // rows x cols, row-major

  CountTable() = default;
  CountTable(int r, int c) : rows(r), cols(c), n(std::size_t(r) * std::size_t(c), 0.0) {}
  double& operator()(int r, int c) { return n[std::size_t(r) * cols + c]; }
  double operator()(int r, int c) const { return n[std::size_t(r) * cols + c]; }
  double row_total(int r) const;
  double total() const;
  CountTable& operator+=(const CountTable& o);
};

// Rows and columns of the table of span (from, to); kStart <= from < to <= IV.
int span_rows(int from);
int span_cols(int to);
// Whether a cell can be non-zero: after collecting, seeds are only lost (col <= row).
bool span_cell_possible(int from, int to, int row, int col);

// The table of span (from, to) of one run. Passages with either count unobserved are skipped. A span from
// kStart to IV of a run with totals only is the 1 x 3 table of its totals.
CountTable span_table(const RunCounts& run, int from, int to);
CountTable sum_span_tables(const std::vector<RunCounts>& runs, int from, int to);

}  // namespace spudsim
