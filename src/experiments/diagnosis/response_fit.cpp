#include "experiments/diagnosis/response_fit.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "experiments/diagnosis/quasi_multinomial.h"
#include "stats/statistics.h"

namespace spudsim {
namespace {

constexpr double kPseudoCount = 0.1;

// One row of one span table across the ensemble's levels, over its possible cells.
struct RowData {
  std::vector<int> cells;                // possible columns
  std::vector<double> x;                 // levels, standardised m / m_L
  std::vector<std::vector<double>> sim;  // per level, counts per cell (with the pseudo-count)
  std::vector<double> bench;             // bench counts per cell
  int ref = 0;                           // index into cells of the reference category
  int degree = 1;
  Eigen::VectorXd beta;   // warm start
  int span = 0, row = 0;  // where it lies: spans[span], row of that span's table
};

int parameters(const RowData& r) { return int(r.cells.size() - 1) * (r.degree + 1); }

void features(double x, int degree, double* f) {
  f[0] = 1.0;
  for (int k = 1; k <= degree; ++k) f[k] = f[k - 1] * x;
}

void probabilities(const RowData& r, const Eigen::VectorXd& beta, double x, std::vector<double>& p) {
  const int k = int(r.cells.size()), P = r.degree + 1;
  double f[3];
  features(x, r.degree, f);
  p.assign(std::size_t(k), 0.0);
  double mx = 0.0;
  std::vector<double> eta(std::size_t(k), 0.0);
  for (int c = 0, idx = 0; c < k; ++c) {
    if (c == r.ref) continue;
    for (int j = 0; j < P; ++j) eta[c] += beta[idx * P + j] * f[j];
    mx = std::max(mx, eta[c]);
    ++idx;
  }
  double s = 0.0;
  for (int c = 0; c < k; ++c) s += (p[c] = std::exp(eta[c] - mx));
  for (double& v : p) v /= s;
}

// Log-likelihood of one observation and its gradient / negative Hessian contributions.
double accumulate(const RowData& r, const Eigen::VectorXd& beta, double x, const std::vector<double>& y,
                  Eigen::VectorXd* g, Eigen::MatrixXd* h) {
  const int k = int(r.cells.size()), P = r.degree + 1;
  std::vector<double> p;
  probabilities(r, beta, x, p);
  double n = 0.0, ll = 0.0;
  for (int c = 0; c < k; ++c) {
    n += y[c];
    if (y[c] > 0.0) ll += y[c] * std::log(std::max(p[c], 1e-300));
  }
  if (!g) return ll;
  double f[3];
  features(x, r.degree, f);
  std::vector<int> map(std::size_t(k), -1);
  for (int c = 0, idx = 0; c < k; ++c)
    if (c != r.ref) map[c] = idx++;
  for (int c = 0; c < k; ++c) {
    if (map[c] < 0) continue;
    for (int j = 0; j < P; ++j) (*g)[map[c] * P + j] += (y[c] - n * p[c]) * f[j];
    for (int c2 = 0; c2 < k; ++c2) {
      if (map[c2] < 0) continue;
      const double w = n * (p[c] * (c == c2) - p[c] * p[c2]);
      for (int j = 0; j < P; ++j)
        for (int j2 = 0; j2 < P; ++j2) (*h)(map[c] * P + j, map[c2] * P + j2) += w * f[j] * f[j2];
    }
  }
  return ll;
}

// Maximises the row's log-likelihood over beta (sim levels, plus the bench at x_bench when it is >= 0).
double fit_row(RowData& r, double x_bench) {
  const int np = parameters(r);
  if (np == 0) {  // one possible cell: probability 1
    return 0.0;
  }
  if (r.beta.size() != np) r.beta = Eigen::VectorXd::Zero(np);
  auto loglik = [&](const Eigen::VectorXd& b, Eigen::VectorXd* g, Eigen::MatrixXd* h) {
    double ll = 0.0;
    for (std::size_t l = 0; l < r.x.size(); ++l) ll += accumulate(r, b, r.x[l], r.sim[l], g, h);
    if (x_bench >= 0.0) ll += accumulate(r, b, x_bench, r.bench, g, h);
    return ll;
  };
  double ll = loglik(r.beta, nullptr, nullptr);
  for (int iteration = 0; iteration < 100; ++iteration) {
    Eigen::VectorXd g = Eigen::VectorXd::Zero(np);
    Eigen::MatrixXd h = Eigen::MatrixXd::Zero(np, np);
    loglik(r.beta, &g, &h);
    h += 1e-9 * Eigen::MatrixXd::Identity(np, np);
    const Eigen::VectorXd step = h.ldlt().solve(g);
    double t = 1.0, next = 0.0;
    Eigen::VectorXd trial;
    for (int halving = 0; halving < 40; ++halving, t *= 0.5) {
      trial = r.beta + t * step;
      next = loglik(trial, nullptr, nullptr);
      if (next >= ll - 1e-12) break;
    }
    if (!(next >= ll - 1e-12)) break;
    r.beta = trial;
    const double gain = next - ll;
    ll = next;
    if (gain < 1e-10 && step.norm() * t < 1e-8) break;
  }
  return ll;
}

struct Model {
  std::vector<RowData> rows;
  double m_max = 1.0;
};

Model build_model(const std::vector<RunCounts>* bench, const EffectEnsemble& e,
                  const std::vector<std::pair<int, int>>& spans) {
  if (e.levels.size() < 2) throw std::invalid_argument("fit_magnitude: " + e.effect + ": need at least 2 magnitudes");
  if (e.levels[0].magnitude != 0.0)
    throw std::invalid_argument("fit_magnitude: " + e.effect + ": the first magnitude must be 0");
  for (std::size_t l = 1; l < e.levels.size(); ++l)
    if (!(e.levels[l].magnitude > e.levels[l - 1].magnitude))
      throw std::invalid_argument("fit_magnitude: " + e.effect + ": magnitudes must increase");
  Model m;
  m.m_max = e.levels.back().magnitude;
  for (std::size_t span = 0; span < spans.size(); ++span) {
    const auto [from, to] = spans[span];
    std::vector<CountTable> level_tables;
    for (const MagnitudeLevel& lv : e.levels) {
      for (const RunCounts& run : lv.runs)
        for (const PassageCounts& p : run.passages)
          if ((from != kStart && p.held[from] < 0) || p.held[to] < 0)
            throw std::invalid_argument("fit_magnitude: " + e.effect + ": a simulated run lacks " +
                                        span_name(from, to));
      level_tables.push_back(sum_span_tables(lv.runs, from, to));
    }
    const CountTable b = bench ? sum_span_tables(*bench, from, to) : CountTable(span_rows(from), span_cols(to));
    for (int row = 0; row < span_rows(from); ++row) {
      if (bench && !(b.row_total(row) > 0.0)) continue;  // no bench data: the row does not depend on m
      RowData r;
      r.span = int(span);
      r.row = row;
      for (int c = 0; c < span_cols(to); ++c)
        if (span_cell_possible(from, to, row, c)) r.cells.push_back(c);
      double best = -1.0;
      for (std::size_t l = 0; l < e.levels.size(); ++l) {
        std::vector<double> y;
        for (const int c : r.cells) y.push_back(level_tables[l](row, c) + kPseudoCount);
        r.sim.push_back(y);
        r.x.push_back(e.levels[l].magnitude / m.m_max);
      }
      for (std::size_t i = 0; i < r.cells.size(); ++i) {
        double s = 0.0;
        for (const auto& y : r.sim) s += y[i];
        if (s > best) {
          best = s;
          r.ref = int(i);
        }
        r.bench.push_back(b(row, r.cells[i]));
      }
      r.degree = std::min<int>(2, int(e.levels.size()) - 1);
      m.rows.push_back(r);
    }
  }
  return m;
}

// The dispersion in the direction the magnitude moves the counts (see response_fit.h). Every run's counts
// are projected on the score of x at x_hat, w_c = d log p_c / dx per row (the fitted curves, which must be
// at x_hat); each run is taken about its group's pooled proportions.
DispersionEstimate directional_dispersion(const Model& model, const std::vector<std::pair<int, int>>& spans,
                                          const std::vector<RunCounts>& bench, const EffectEnsemble& e, double x_hat) {
  std::vector<std::vector<double>> w(model.rows.size());
  const double h = 1e-4;
  for (std::size_t i = 0; i < model.rows.size(); ++i) {
    const RowData& r = model.rows[i];
    if (parameters(r) == 0) continue;  // one possible cell: no direction
    std::vector<double> lo, hi;
    probabilities(r, r.beta, x_hat - h, lo);
    probabilities(r, r.beta, x_hat + h, hi);
    for (std::size_t c = 0; c < r.cells.size(); ++c)
      w[i].push_back((std::log(std::max(hi[c], 1e-300)) - std::log(std::max(lo[c], 1e-300))) / (2.0 * h));
  }
  DispersionEstimate d;
  auto add_group = [&](const std::vector<RunCounts>& runs) {
    std::vector<std::vector<CountTable>> tables(spans.size());  // [span][run]
    for (std::size_t s = 0; s < spans.size(); ++s)
      for (const RunCounts& run : runs) tables[s].push_back(span_table(run, spans[s].first, spans[s].second));
    std::vector<std::vector<double>> pooled(model.rows.size());
    for (std::size_t i = 0; i < model.rows.size(); ++i) {
      const RowData& r = model.rows[i];
      if (w[i].empty()) continue;
      double total = 0.0;
      pooled[i].assign(r.cells.size(), 0.0);
      for (const CountTable& t : tables[std::size_t(r.span)])
        for (std::size_t c = 0; c < r.cells.size(); ++c) {
          pooled[i][c] += t(r.row, r.cells[c]);
          total += t(r.row, r.cells[c]);
        }
      for (double& v : pooled[i]) v = total > 0.0 ? v / total : 0.0;
    }
    int used = 0;
    for (std::size_t k = 0; k < runs.size(); ++k) {
      double score = 0.0, variance = 0.0;
      for (std::size_t i = 0; i < model.rows.size(); ++i) {
        const RowData& r = model.rows[i];
        if (w[i].empty()) continue;
        const CountTable& t = tables[std::size_t(r.span)][k];
        double n = 0.0, mean = 0.0, square = 0.0;
        for (std::size_t c = 0; c < r.cells.size(); ++c) {
          n += t(r.row, r.cells[c]);
          mean += pooled[i][c] * w[i][c];
          square += pooled[i][c] * w[i][c] * w[i][c];
        }
        for (std::size_t c = 0; c < r.cells.size(); ++c) score += (t(r.row, r.cells[c]) - n * pooled[i][c]) * w[i][c];
        variance += n * (square - mean * mean);
      }
      if (!(variance > 0.0)) continue;
      d.pearson += score * score / variance;
      ++used;
    }
    if (used > 1) d.df += used - 1;
  };
  add_group(bench);
  for (const MagnitudeLevel& lv : e.levels) add_group(lv.runs);
  return d;
}

std::vector<std::pair<int, int>> spans_of(const std::vector<RunCounts>& bench) {
  std::vector<std::pair<int, int>> spans;
  int from = kStart;
  for (const int to : observed_stages(bench)) {
    spans.emplace_back(from, to);
    from = to;
  }
  return spans;
}

}  // namespace

double interval_critical(double level, int dispersion_df) {
  const double alpha = 1.0 - level;
  if (dispersion_df > 0) return f_critical(alpha, 1.0, dispersion_df);
  return std::pow(normal_quantile(1.0 - 0.5 * alpha), 2);  // chi^2_1: the dispersion taken as known
}

MagnitudeEstimate fit_magnitude(const std::vector<RunCounts>& bench, const EffectEnsemble& e,
                                const MagnitudeFitOptions& o) {
  if (bench.empty()) throw std::invalid_argument("fit_magnitude: no bench runs");
  if (!(o.level > 0.0 && o.level < 1.0) || o.grid < 3) throw std::invalid_argument("fit_magnitude: bad options");
  const auto spans = spans_of(bench);
  Model model = build_model(&bench, e, spans);
  MagnitudeEstimate out;
  out.effect = e.effect;
  for (const auto& [from, to] : spans) {
    out.spans_from.push_back(from);
    out.spans_to.push_back(to);
  }
  // Dispersion: bench runs about the bench, each level's runs about the level, over the spans used.
  DispersionEstimate d;
  for (const auto& [from, to] : spans) {
    std::vector<CountTable> t;
    for (const RunCounts& r : bench) t.push_back(span_table(r, from, to));
    d += between_run_dispersion(t);
    for (const MagnitudeLevel& lv : e.levels) {
      std::vector<CountTable> s;
      for (const RunCounts& r : lv.runs) s.push_back(span_table(r, from, to));
      d += between_run_dispersion(s);
    }
  }
  out.dispersion = std::max(d.phi(o.assumed_dispersion), 1e-12);
  out.dispersion_df = d.df;
  auto profile = [&](double m) {
    double ll = 0.0;
    for (RowData& r : model.rows) ll += fit_row(r, m / model.m_max);
    return ll / out.dispersion;
  };
  // Grid, then golden section about the best grid point.
  std::vector<double> ms, ls;
  for (int i = 0; i < o.grid; ++i) {
    ms.push_back(model.m_max * i / (o.grid - 1));
    ls.push_back(profile(ms.back()));
  }
  const int best = int(std::max_element(ls.begin(), ls.end()) - ls.begin());
  double a = ms[std::max(0, best - 1)], b = ms[std::min(o.grid - 1, best + 1)];
  const double golden = 0.5 * (std::sqrt(5.0) - 1.0);
  double c1 = b - golden * (b - a), c2 = a + golden * (b - a);
  double f1 = profile(c1), f2 = profile(c2);
  for (int i = 0; i < 40; ++i) {
    if (f1 > f2) {
      b = c2;
      c2 = c1;
      f2 = f1;
      c1 = b - golden * (b - a);
      f1 = profile(c1);
    } else {
      a = c1;
      c1 = c2;
      f1 = f2;
      c2 = a + golden * (b - a);
      f2 = profile(c2);
    }
  }
  out.magnitude = 0.5 * (a + b);
  out.log_likelihood = profile(out.magnitude);
  if (ls[best] > out.log_likelihood) {
    out.magnitude = ms[best];
    out.log_likelihood = ls[best];
  }
  out.log_likelihood_at_zero = ls[0];
  out.likelihood_ratio = std::max(0.0, 2.0 * (out.log_likelihood - out.log_likelihood_at_zero));
  for (int i = 0; i < o.grid; ++i) out.profile.emplace_back(ms[i], 2.0 * (out.log_likelihood - ls[i]));

  // The interval's dispersion: the design effect of the magnitude's own direction, on its own df.
  profile(out.magnitude);  // every row's curve at m_hat
  const DispersionEstimate directional = directional_dispersion(model, spans, bench, e, out.magnitude / model.m_max);
  out.interval_dispersion = directional.df > 0 ? std::max(directional.phi(), 1e-12) : out.dispersion;
  out.interval_dispersion_df = directional.df > 0 ? directional.df : out.dispersion_df;
  out.critical = interval_critical(o.level, out.interval_dispersion_df);
  const double to_interval = out.dispersion / out.interval_dispersion;
  auto inside = [&](double m) { return 2.0 * (out.log_likelihood - profile(m)) * to_interval <= out.critical; };
  auto crossing = [&](double in, double outside) {
    for (int i = 0; i < 40; ++i) {
      const double mid = 0.5 * (in + outside);
      (inside(mid) ? in : outside) = mid;
    }
    return 0.5 * (in + outside);
  };
  // Lower end: the first grid point below m_hat outside the interval, else 0.
  out.lower = 0.0;
  out.lower_bounded = false;
  for (int i = best; i >= 0; --i)
    if (ms[i] < out.magnitude && out.profile[i].second * to_interval > out.critical) {
      out.lower = crossing(out.magnitude, ms[i]);
      out.lower_bounded = true;
      break;
    }
  out.upper = model.m_max;
  out.upper_bounded = false;
  for (int i = best; i < o.grid; ++i)
    if (ms[i] > out.magnitude && out.profile[i].second * to_interval > out.critical) {
      out.upper = crossing(out.magnitude, ms[i]);
      out.upper_bounded = true;
      break;
    }
  if (!out.lower_bounded) out.note = "one-sided: the data cannot exclude magnitude 0 at this level";
  if (!out.upper_bounded)
    out.note +=
        std::string(out.note.empty() ? "" : "; ") + "the upper limit lies beyond the largest simulated magnitude";
  return out;
}

std::vector<double> predicted_span(const EffectEnsemble& e, int from, int to, double magnitude) {
  Model model = build_model(nullptr, e, {{from, to}});
  std::vector<double> out(std::size_t(span_rows(from) * span_cols(to)), 0.0);
  for (int row = 0; row < span_rows(from); ++row) {
    RowData& r = model.rows[std::size_t(row)];
    double seen = 0.0;
    for (const MagnitudeLevel& lv : e.levels) seen += sum_span_tables(lv.runs, from, to).row_total(row);
    if (!(seen > 0.0)) {
      for (int c = 0; c < span_cols(to); ++c)
        out[std::size_t(row * span_cols(to) + c)] = std::numeric_limits<double>::quiet_NaN();
      continue;
    }
    fit_row(r, -1.0);
    std::vector<double> p;
    if (parameters(r) == 0) {
      p.assign(1, 1.0);
    } else {
      probabilities(r, r.beta, magnitude / model.m_max, p);
    }
    for (std::size_t i = 0; i < r.cells.size(); ++i) out[std::size_t(row * span_cols(to) + r.cells[i])] = p[i];
  }
  return out;
}

}  // namespace spudsim
