#include "experiments/diagnosis/stage_data.h"

#include <stdexcept>

namespace spudsim {

const char* stage_name(int stage) {
  switch (stage) {
    case 0:
      return "I collecting";
    case 1:
      return "II bridging";
    case 2:
      return "III carrying";
    case 3:
      return "IV throwing";
    default:
      return "before collecting";
  }
}

std::string span_name(int from, int to) {
  if (to == from + 1) return stage_name(to);
  return std::string(stage_name(from + 1)) + " - " + stage_name(to);
}

int outlet_category(int seeds) {
  if (seeds < 0) throw std::invalid_argument("outlet category of a negative seed count " + std::to_string(seeds));
  return seeds >= 2 ? 2 : seeds;
}

OutletCounts outlet_counts(const RunCounts& run) {
  if (run.passages.empty()) return run.totals;
  OutletCounts c;
  for (std::size_t i = 0; i < run.passages.size(); ++i) {
    const int s = run.passages[i].held[kOutletStage];
    if (s < 0) throw std::invalid_argument("passage " + std::to_string(i) + ": outlet count not observed");
    (s == 0 ? c.missing : s == 1 ? c.single : c.multiple) += 1;
  }
  return c;
}

OutletCounts sum_outlet_counts(const std::vector<RunCounts>& runs) {
  OutletCounts s;
  for (const RunCounts& r : runs) {
    const OutletCounts c = outlet_counts(r);
    s.missing += c.missing;
    s.single += c.single;
    s.multiple += c.multiple;
  }
  return s;
}

OutletRates outlet_rates(const OutletCounts& c) {
  const double n = double(c.total());
  if (!(n > 0.0)) throw std::invalid_argument("outlet rates of an empty count");
  return {c.missing / n, c.single / n, c.multiple / n};
}

std::string check_run(const RunCounts& run) {
  if (run.passages.empty()) {
    if (run.totals.missing < 0 || run.totals.single < 0 || run.totals.multiple < 0) return "negative total";
    if (run.totals.total() == 0) return "no passages";
    return "";
  }
  for (std::size_t i = 0; i < run.passages.size(); ++i) {
    const auto& h = run.passages[i].held;
    int previous = -1, previous_stage = -1;
    for (int k = 0; k < kStageCount; ++k) {
      if (h[k] < -1)
        return "passage " + std::to_string(i) + ": " + stage_name(k) + " count " + std::to_string(h[k]) +
               " is negative (-1 marks a count not observed)";
      if (h[k] < 0) continue;
      if (previous >= 0 && h[k] > previous)
        return "passage " + std::to_string(i) + ": " + stage_name(k) + " holds " + std::to_string(h[k]) +
               " seeds, more than the " + std::to_string(previous) + " after " + stage_name(previous_stage) +
               " (seeds are only lost after collecting)";
      previous = h[k];
      previous_stage = k;
    }
    if (h[kOutletStage] < 0) return "passage " + std::to_string(i) + ": the outlet count (IV throwing) is not observed";
  }
  return "";
}

std::vector<int> observed_stages(const std::vector<RunCounts>& runs) {
  std::vector<int> out;
  for (int k = 0; k < kOutletStage; ++k) {
    bool all = !runs.empty();
    for (const RunCounts& r : runs) {
      if (r.passages.empty()) all = false;
      for (const PassageCounts& p : r.passages) all = all && p.held[k] >= 0;
    }
    if (all) out.push_back(k);
  }
  out.push_back(kOutletStage);
  return out;
}

double CountTable::row_total(int r) const {
  double s = 0.0;
  for (int c = 0; c < cols; ++c) s += (*this)(r, c);
  return s;
}

double CountTable::total() const {
  double s = 0.0;
  for (const double v : n) s += v;
  return s;
}

CountTable& CountTable::operator+=(const CountTable& o) {
  if (o.rows != rows || o.cols != cols) throw std::invalid_argument("adding count tables of different shapes");
  for (std::size_t i = 0; i < n.size(); ++i) n[i] += o.n[i];
  return *this;
}

int span_rows(int from) { return from == kStart ? 1 : kHeldStates; }
int span_cols(int to) { return to == kOutletStage ? kOutletCategories : kHeldStates; }

bool span_cell_possible(int from, int /*to*/, int row, int col) { return from == kStart || col <= row; }

namespace {
int state_at(int stage, int seeds) { return stage == kOutletStage ? outlet_category(seeds) : held_state(seeds); }
void check_span(int from, int to) {
  if (!(from >= kStart && from < to && to <= kOutletStage))
    throw std::invalid_argument("span (" + std::to_string(from) + ", " + std::to_string(to) + ") out of range");
}
}  // namespace

CountTable span_table(const RunCounts& run, int from, int to) {
  check_span(from, to);
  CountTable t(span_rows(from), span_cols(to));
  if (run.passages.empty()) {
    if (from != kStart || to != kOutletStage)
      throw std::invalid_argument("a run with totals only has no " + span_name(from, to) + " table");
    t(0, 0) = double(run.totals.missing);
    t(0, 1) = double(run.totals.single);
    t(0, 2) = double(run.totals.multiple);
    return t;
  }
  for (const PassageCounts& p : run.passages) {
    const int a = from == kStart ? 0 : p.held[from];
    const int b = p.held[to];
    if (a < 0 || b < 0) continue;
    t(from == kStart ? 0 : state_at(from, a), state_at(to, b)) += 1.0;
  }
  return t;
}

CountTable sum_span_tables(const std::vector<RunCounts>& runs, int from, int to) {
  CountTable t(span_rows(from), span_cols(to));
  for (const RunCounts& r : runs) t += span_table(r, from, to);
  return t;
}

}  // namespace spudsim
