#include "experiments/diagnosis/quasi_multinomial.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Dense>

#include "stats/statistics.h"

namespace spudsim {

DispersionEstimate between_run_dispersion(const std::vector<CountTable>& runs) {
  DispersionEstimate d;
  if (runs.empty()) return d;
  CountTable pooled(runs[0].rows, runs[0].cols);
  for (const CountTable& t : runs) pooled += t;
  for (int r = 0; r < pooled.rows; ++r) {
    const double total = pooled.row_total(r);
    if (!(total > 0.0)) continue;
    int seen = 0;
    for (int c = 0; c < pooled.cols; ++c) seen += pooled(r, c) > 0.0;
    int runs_with = 0;
    for (const CountTable& t : runs) {
      const double nr = t.row_total(r);
      if (!(nr > 0.0)) continue;
      ++runs_with;
      for (int c = 0; c < pooled.cols; ++c) {
        const double p = pooled(r, c) / total;
        if (p > 0.0) {
          const double e = nr * p;
          d.pearson += (t(r, c) - e) * (t(r, c) - e) / e;
        }
      }
    }
    if (runs_with > 1 && seen > 1) d.df += (runs_with - 1) * (seen - 1);
  }
  return d;
}

GroupDeviance two_group_deviance(const CountTable& a, const CountTable& b) {
  if (a.rows != b.rows || a.cols != b.cols) throw std::invalid_argument("two_group_deviance: tables differ in shape");
  GroupDeviance g;
  for (int r = 0; r < a.rows; ++r) {
    const double na = a.row_total(r), nb = b.row_total(r);
    if (!(na > 0.0) || !(nb > 0.0)) continue;
    int seen = 0;
    for (int c = 0; c < a.cols; ++c) {
      const double pooled = (a(r, c) + b(r, c)) / (na + nb);
      if (!(pooled > 0.0)) continue;
      ++seen;
      if (a(r, c) > 0.0) g.g2 += 2.0 * a(r, c) * std::log(a(r, c) / (na * pooled));
      if (b(r, c) > 0.0) g.g2 += 2.0 * b(r, c) * std::log(b(r, c) / (nb * pooled));
    }
    if (seen > 1) g.df += seen - 1;
  }
  g.g2 = std::max(0.0, g.g2);
  return g;
}

SpanTestResult test_span(const std::vector<RunCounts>& bench, const std::vector<RunCounts>& simulation, int from,
                         int to, double assumed_dispersion) {
  SpanTestResult s;
  s.from = from;
  s.to = to;
  s.name = span_name(from, to);
  std::vector<CountTable> tb, ts;
  for (const RunCounts& r : bench) tb.push_back(span_table(r, from, to));
  for (const RunCounts& r : simulation) ts.push_back(span_table(r, from, to));
  DispersionEstimate d = between_run_dispersion(tb);
  d += between_run_dispersion(ts);
  s.dispersion = std::max(d.phi(assumed_dispersion), 1e-12);  // 1e-12: runs identical to their pooled proportions
  s.dispersion_df = d.df;
  CountTable pb(span_rows(from), span_cols(to)), ps(span_rows(from), span_cols(to));
  for (const CountTable& t : tb) pb += t;
  for (const CountTable& t : ts) ps += t;
  const GroupDeviance g = two_group_deviance(pb, ps);
  s.deviance = g.g2;
  s.df = g.df;
  s.spread = rao_scott_spread(tb, ts);
  const QuasiTest q = quasi_test(g.g2, g.df, s.dispersion, d.df, s.spread);
  s.statistic = q.statistic;
  s.p_value = q.p_value;
  return s;
}

std::vector<SpanTestResult> test_observed_spans(const std::vector<RunCounts>& bench,
                                                const std::vector<RunCounts>& simulation, double assumed_dispersion) {
  const std::vector<int> simulated = observed_stages(simulation);
  std::vector<SpanTestResult> spans;
  int from = kStart;
  for (const int to : observed_stages(bench)) {
    if (std::find(simulated.begin(), simulated.end(), to) == simulated.end())
      throw std::invalid_argument(std::string("the bench observes ") + stage_name(to) +
                                  " on every passage, the simulation does not");
    spans.push_back(test_span(bench, simulation, from, to, assumed_dispersion));
    from = to;
  }
  return spans;
}

QuasiTest quasi_test(double deviance, int df1, double phi, int df2, double spread) {
  QuasiTest t;
  t.df1 = df1;
  t.df2 = df2;
  const double scale = 1.0 + std::max(0.0, spread);
  t.df1_effective = df1 / scale;
  t.df2_effective = df2 / scale;
  if (df1 <= 0) return t;
  if (!(phi > 0.0)) phi = std::numeric_limits<double>::min();
  if (df2 > 0) {
    t.statistic = deviance / df1 / phi;
    t.p_value = f_survival(t.statistic, t.df1_effective, t.df2_effective);
  } else {
    t.statistic = deviance / phi;
    t.p_value = chi_square_survival(t.statistic / scale, t.df1_effective);
  }
  return t;
}

double rao_scott_spread(const std::vector<CountTable>& bench, const std::vector<CountTable>& simulation) {
  if (bench.empty() || simulation.empty()) return 0.0;
  const int rows = bench[0].rows, cols = bench[0].cols;
  CountTable pooled_b(rows, cols), pooled_s(rows, cols);
  for (const CountTable& t : bench) pooled_b += t;
  for (const CountTable& t : simulation) pooled_s += t;
  double sum_delta = 0.0, sum_delta2 = 0.0;
  int df1 = 0;
  for (int r = 0; r < rows; ++r) {
    const double nb = pooled_b.row_total(r), ns = pooled_s.row_total(r);
    if (!(nb > 0.0) || !(ns > 0.0)) continue;
    std::vector<int> seen;
    for (int c = 0; c < cols; ++c)
      if (pooled_b(r, c) + pooled_s(r, c) > 0.0) seen.push_back(c);
    const int q = int(seen.size()) - 1;  // the last category seen is the redundant one
    if (q < 1) continue;
    Eigen::VectorXd p(q);
    for (int j = 0; j < q; ++j)
      p[j] = (pooled_b(r, seen[std::size_t(j)]) + pooled_s(r, seen[std::size_t(j)])) / (nb + ns);
    const Eigen::MatrixXd multinomial = (Eigen::MatrixXd(p.asDiagonal()) - p * p.transpose()) * (1.0 / nb + 1.0 / ns);
    Eigen::MatrixXd between = Eigen::MatrixXd::Zero(q, q);
    bool any = false;
    for (const auto* group : {&bench, &simulation}) {
      const CountTable& pooled = group == &bench ? pooled_b : pooled_s;
      const double n = pooled.row_total(r);
      Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(q, q);
      int runs = 0;
      for (const CountTable& t : *group) {
        const double nr = t.row_total(r);
        if (!(nr > 0.0)) continue;
        ++runs;
        Eigen::VectorXd e(q);
        for (int j = 0; j < q; ++j) e[j] = t(r, seen[std::size_t(j)]) - nr * pooled(r, seen[std::size_t(j)]) / n;
        sum += e * e.transpose();
      }
      if (runs < 2) continue;
      between += sum * (double(runs) / (runs - 1)) / (n * n);
      any = true;
    }
    if (!any) continue;
    const Eigen::MatrixXd effects = multinomial.ldlt().solve(between);
    sum_delta += effects.trace();
    sum_delta2 += (effects * effects).trace();
    df1 += q;
  }
  if (df1 == 0 || !(sum_delta > 0.0)) return 0.0;
  const double mean = sum_delta / df1;
  return std::max(0.0, sum_delta2 / (df1 * mean * mean) - 1.0);
}

namespace {

// Regularized upper incomplete gamma Q(a, x).
double gamma_q(double a, double x) {
  if (x <= 0.0) return 1.0;
  const double gln = std::lgamma(a);
  if (x < a + 1.0) {  // series for P
    double ap = a, sum = 1.0 / a, del = sum;
    for (int n = 0; n < 100000; ++n) {
      ap += 1.0;
      del *= x / ap;
      sum += del;
      if (std::abs(del) < std::abs(sum) * 1e-16) break;
    }
    return 1.0 - sum * std::exp(-x + a * std::log(x) - gln);
  }
  const double tiny = 1e-300;  // continued fraction for Q (modified Lentz)
  double b = x + 1.0 - a, c = 1.0 / tiny, d = 1.0 / b, h = d;
  for (int i = 1; i < 100000; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (std::abs(del - 1.0) < 1e-16) break;
  }
  return std::exp(-x + a * std::log(x) - gln) * h;
}

}  // namespace

double chi_square_survival(double x, double df) {
  if (!(df > 0.0)) throw std::invalid_argument("chi-square with df <= 0");
  return gamma_q(df / 2.0, x / 2.0);
}

double noncentral_chi_square_survival(double x, double df, double lambda) {
  if (!(lambda > 0.0)) return chi_square_survival(x, df);
  const double mu = lambda / 2.0;
  // Sum from the Poisson mode outwards so large lambda keeps its digits.
  const int mode = int(std::floor(mu));
  auto weight = [&](int j) { return std::exp(-mu + j * std::log(mu) - std::lgamma(j + 1.0)); };
  double sum = 0.0, mass = 0.0;
  for (int j = mode; j >= 0; --j) {
    const double w = weight(j);
    sum += w * chi_square_survival(x, df + 2.0 * j);
    mass += w;
    if (w < 1e-16 && j < mode) break;
  }
  for (int j = mode + 1; mass < 1.0 - 1e-14 && j < mode + 100000; ++j) {
    const double w = weight(j);
    sum += w * chi_square_survival(x, df + 2.0 * j);
    mass += w;
    if (w < 1e-17) break;
  }
  return sum;
}

double noncentral_f_survival(double x, double d1, double d2, double lambda) {
  if (!(d1 > 0.0 && d2 > 0.0)) throw std::invalid_argument("noncentral F with df <= 0");
  if (x <= 0.0) return 1.0;
  const double y = d2 / (d2 + d1 * x);
  const double mu = lambda / 2.0;
  if (!(mu > 0.0)) return regularized_incomplete_beta(d2 / 2.0, d1 / 2.0, y);
  const int mode = int(std::floor(mu));
  auto weight = [&](int j) { return std::exp(-mu + j * std::log(mu) - std::lgamma(j + 1.0)); };
  double sum = 0.0, mass = 0.0;
  for (int j = mode; j >= 0; --j) {
    const double w = weight(j);
    sum += w * regularized_incomplete_beta(d2 / 2.0, d1 / 2.0 + j, y);
    mass += w;
    if (w < 1e-16 && j < mode) break;
  }
  for (int j = mode + 1; mass < 1.0 - 1e-14 && j < mode + 100000; ++j) {
    const double w = weight(j);
    sum += w * regularized_incomplete_beta(d2 / 2.0, d1 / 2.0 + j, y);
    mass += w;
    if (w < 1e-17) break;
  }
  return sum;
}

double noncentrality_for_power(double critical, double df1, double power, double df2) {
  if (!(power > 0.0 && power < 1.0)) throw std::invalid_argument("power must lie in (0, 1)");
  auto power_at = [&](double lambda) {
    return df2 > 0.0 ? noncentral_f_survival(critical, df1, df2, lambda)
                     : noncentral_chi_square_survival(critical, df1, lambda);
  };
  double lo = 0.0, hi = 1.0;
  while (power_at(hi) < power && hi < 1e9) hi *= 2.0;
  for (int i = 0; i < 80; ++i) {
    const double mid = 0.5 * (lo + hi);
    (power_at(mid) < power ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace spudsim
