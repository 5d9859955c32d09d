#include "experiments/diagnosis/stage_localisation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <stdexcept>

#include "experiments/diagnosis/quasi_multinomial.h"

namespace spudsim {
namespace {

using Matrix = std::vector<std::vector<double>>;

std::vector<CountTable> tables_of(const std::vector<RunCounts>& runs, int from, int to) {
  std::vector<CountTable> t;
  for (const RunCounts& r : runs) t.push_back(span_table(r, from, to));
  return t;
}

// Row-normalised kernel of a pooled span table; a row never seen keeps its seeds.
Matrix kernel_of(const CountTable& t, int to) {
  Matrix k(std::size_t(t.rows), std::vector<double>(std::size_t(t.cols), 0.0));
  for (int r = 0; r < t.rows; ++r) {
    const double n = t.row_total(r);
    for (int c = 0; c < t.cols; ++c) k[r][c] = n > 0.0 ? t(r, c) / n : 0.0;
    if (!(n > 0.0)) k[r][std::size_t(std::min(r, span_cols(to) - 1))] = 1.0;
  }
  return k;
}

Matrix multiply(const Matrix& a, const Matrix& b) {
  Matrix c(a.size(), std::vector<double>(b[0].size(), 0.0));
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t k = 0; k < b.size(); ++k)
      for (std::size_t j = 0; j < b[0].size(); ++j) c[i][j] += a[i][k] * b[k][j];
  return c;
}

std::string pct(double f) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f %%", 100.0 * f);
  return b;
}

const char* const kCategory[3] = {"missing", "single", "multiple"};

// The reachable-set fit for one stage (see the header).
StageExplanation explain_by_stage(int stage, const std::vector<double>& before, const Matrix& after,
                                  const OutletCounts& bench, double n_sim, double phi, int df2, double alpha) {
  StageExplanation e;
  e.stage = stage;
  const double n[3] = {double(bench.missing), double(bench.single), double(bench.multiple)};
  const double nb = n[0] + n[1] + n[2];
  e.bench = outlet_rates(bench);
  const int rows = int(before.size()), mids = int(after.size());
  auto allowed = [&](int i, int j) { return stage == 0 || j <= i; };
  // Ranges per category over the reachable set (separable: each row picks its best allowed target).
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  for (int c = 0; c < 3; ++c)
    for (int i = 0; i < rows; ++i) {
      double mn = 1e300, mx = -1e300;
      for (int j = 0; j < mids; ++j)
        if (allowed(i, j)) {
          mn = std::min(mn, after[j][c]);
          mx = std::max(mx, after[j][c]);
        }
      lo[c] += before[i] * mn;
      hi[c] += before[i] * mx;
    }
  e.reachable_min = {lo[0], lo[1], lo[2]};
  e.reachable_max = {hi[0], hi[1], hi[2]};
  // EM over the latent (i, j): weights w(i, j), each row's weights summing to one.
  Matrix w(std::size_t(rows), std::vector<double>(std::size_t(mids), 0.0));
  for (int i = 0; i < rows; ++i) {
    int k = 0;
    for (int j = 0; j < mids; ++j) k += allowed(i, j);
    for (int j = 0; j < mids; ++j) w[i][j] = allowed(i, j) ? 1.0 / k : 0.0;
  }
  double q[3] = {0, 0, 0};
  auto predict = [&]() {
    for (int c = 0; c < 3; ++c) {
      q[c] = 0.0;
      for (int i = 0; i < rows; ++i)
        for (int j = 0; j < mids; ++j) q[c] += before[i] * w[i][j] * after[j][c];
    }
  };
  for (int iteration = 0; iteration < 2000; ++iteration) {
    predict();
    Matrix next(std::size_t(rows), std::vector<double>(std::size_t(mids), 0.0));
    double change = 0.0;
    for (int i = 0; i < rows; ++i) {
      double s = 0.0;
      for (int j = 0; j < mids; ++j) {
        if (w[i][j] <= 0.0) continue;
        double r = 0.0;
        for (int c = 0; c < 3; ++c)
          if (q[c] > 0.0) r += n[c] * before[i] * w[i][j] * after[j][c] / q[c];
        next[i][j] = r;
        s += r;
      }
      for (int j = 0; j < mids; ++j) {
        const double v = s > 0.0 ? next[i][j] / s : w[i][j];
        change = std::max(change, std::abs(v - w[i][j]));
        w[i][j] = v;
      }
    }
    if (change < 1e-12) break;
  }
  predict();
  e.closest = {q[0], q[1], q[2]};
  double g2 = 0.0;
  for (int c = 0; c < 3; ++c)
    if (n[c] > 0.0) g2 += 2.0 * n[c] * std::log(n[c] / (nb * std::max(q[c], 1e-300)));
  g2 = std::max(0.0, g2) * n_sim / (nb + n_sim);
  const QuasiTest t = quasi_test(g2, 2, phi, df2);
  e.statistic = t.statistic;
  e.p_value = t.p_value;
  e.can_explain = t.p_value >= alpha;
  if (!e.can_explain) {
    const double bench_rate[3] = {e.bench.missing, e.bench.single, e.bench.multiple};
    int worst = -1;
    double worst_z = 0.0;
    for (int c = 0; c < 3; ++c) {
      const double se = std::sqrt(phi * std::max(bench_rate[c] * (1 - bench_rate[c]), 1e-6) / nb);
      const double z = std::max(bench_rate[c] - hi[c], lo[c] - bench_rate[c]) / se;
      if (z > worst_z) {
        worst_z = z;
        worst = c;
      }
    }
    if (worst >= 0) {
      const bool above = bench_rate[worst] > hi[worst];
      e.reason = "the bench has " + pct(bench_rate[worst]) + " " + kCategory[worst] + "; a change of " +
                 stage_name(stage) + " alone can give at " + (above ? "most " : "least ") +
                 pct(above ? hi[worst] : lo[worst]);
      if (above && worst == 2 && stage > 0)
        e.reason += ", since only " + pct(std::accumulate(before.begin() + 2, before.end(), 0.0)) +
                    " of the simulated spoons hold 2 or more seeds after " + stage_name(stage - 1);
    } else {
      e.reason = "the bench's combination of rates (M1 " + pct(e.bench.missing) + ", multiples " +
                 pct(e.bench.multiple) + ") lies outside what " + stage_name(stage) + " alone can reach (closest: M1 " +
                 pct(q[0]) + ", multiples " + pct(q[2]) + ")";
    }
  }
  return e;
}

}  // namespace

std::vector<double> holm_adjust(const std::vector<double>& p) {
  const std::size_t m = p.size();
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p[a] < p[b]; });
  std::vector<double> adjusted(m);
  double running = 0.0;
  for (std::size_t rank = 0; rank < m; ++rank) {
    running = std::max(running, std::min(1.0, double(m - rank) * p[order[rank]]));
    adjusted[order[rank]] = running;
  }
  return adjusted;
}

LocalisationResult localise_gap(const std::vector<RunCounts>& bench, const std::vector<RunCounts>& simulation,
                                const LocalisationOptions& o) {
  if (bench.empty() || simulation.empty()) throw std::invalid_argument("localise_gap: need runs in both groups");
  LocalisationResult result;
  const std::vector<int> observed = observed_stages(bench);
  const std::vector<int> sim_observed = observed_stages(simulation);
  result.stage_counts = observed.size() > 1;
  if (result.stage_counts) {
    try {
      result.spans = test_observed_spans(bench, simulation, o.assumed_dispersion);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("localise_gap: ") + e.what());
    }
    std::vector<double> p;
    for (const SpanTestResult& span : result.spans) p.push_back(span.p_value);
    const std::vector<double> adjusted = holm_adjust(p);
    for (std::size_t i = 0; i < result.spans.size(); ++i) {
      result.spans[i].p_holm = adjusted[i];
      result.spans[i].significant = adjusted[i] < o.alpha;
      if (result.spans[i].significant) result.located.push_back(result.spans[i].name);
    }
    result.summary =
        result.located.empty() ? "no stage differs significantly after Holm's correction" : "the gap lies in: ";
    for (std::size_t i = 0; i < result.located.size(); ++i) result.summary += (i ? ", " : "") + result.located[i];
    return result;
  }

  if (sim_observed.size() < std::size_t(kStageCount))
    throw std::invalid_argument(
        "localise_gap: explaining outlet counts needs simulated runs with every stage observed");
  const CountTable c0 = sum_span_tables(simulation, kStart, 0);
  const Matrix k1 = kernel_of(sum_span_tables(simulation, 0, 1), 1);
  const Matrix k2 = kernel_of(sum_span_tables(simulation, 1, 2), 2);
  const Matrix k3 = kernel_of(sum_span_tables(simulation, 2, 3), 3);
  std::vector<double> p0(kHeldStates);
  for (int j = 0; j < kHeldStates; ++j) p0[j] = c0(0, j) / c0.total();
  auto row_times = [](const std::vector<double>& v, const Matrix& m) {
    std::vector<double> out(m[0].size(), 0.0);
    for (std::size_t i = 0; i < v.size(); ++i)
      for (std::size_t j = 0; j < m[0].size(); ++j) out[j] += v[i] * m[i][j];
    return out;
  };
  Matrix identity3(3, std::vector<double>(3, 0.0));
  for (int i = 0; i < 3; ++i) identity3[i][i] = 1.0;
  const std::vector<std::vector<double>> before = {{1.0}, p0, row_times(p0, k1), row_times(row_times(p0, k1), k2)};
  const std::vector<Matrix> after = {multiply(multiply(k1, k2), k3), multiply(k2, k3), k3, identity3};

  const auto tb = tables_of(bench, kStart, kOutletStage), ts = tables_of(simulation, kStart, kOutletStage);
  DispersionEstimate d = between_run_dispersion(tb);
  d += between_run_dispersion(ts);
  const double phi = std::max(d.phi(o.assumed_dispersion), 1e-12);
  const OutletCounts nb = sum_outlet_counts(bench);
  const double ns = double(sum_outlet_counts(simulation).total());
  for (int k = 0; k < kStageCount; ++k) {
    result.stages.push_back(explain_by_stage(k, before[k], after[k], nb, ns, phi, d.df, o.alpha));
    if (result.stages.back().can_explain) result.located.push_back(stage_name(k));
  }
  result.summary = result.located.empty() ? "no single stage can explain the outlet counts"
                                          : "stages that can explain the outlet counts alone: ";
  for (std::size_t i = 0; i < result.located.size(); ++i) result.summary += (i ? ", " : "") + result.located[i];
  for (const StageExplanation& e : result.stages)
    if (!e.can_explain) result.summary += std::string("; ") + stage_name(e.stage) + " ruled out: " + e.reason;
  return result;
}

}  // namespace spudsim
