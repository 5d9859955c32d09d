#include "stats/statistics.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace spudsim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void require(bool ok, const char* function, const char* what, double value) {
  if (ok) return;
  std::ostringstream msg;
  msg << function << ": " << what << ", got " << value;
  throw std::invalid_argument(msg.str());
}

// The continued fraction K = 1 / (1 + d1 / (1 + d2 / (1 + ...))) of I_x(a, b) (see the header), by the
// modified Lentz method: K is the limit of f_j = f_(j-1) C_j D_j with C_j = 1 + a_j / C_(j-1),
// D_j = 1 / (1 + a_j D_(j-1)), partial numerators a_1 = 1, a_(m+1) = d_m; zeros replaced by a tiny number.
// It converges fast for x < (a+1)/(a+b+2), the only place it is called, in O(sqrt(max(a, b))) terms.
double incomplete_beta_fraction(double a, double b, double x) {
  constexpr double kTiny = 1e-300;
  constexpr double kEps = 1e-16;
  constexpr int kMaxTerms = 100000;
  double f = kTiny;  // b_0 = 0
  double c = f;
  double d = 0.0;
  for (int j = 1; j <= kMaxTerms; ++j) {
    double numerator = 1.0;  // a_1
    if (j > 1) {
      const int n = j - 1;  // the index of d_n
      const double m = double(n / 2);
      numerator = (n % 2 == 1) ? -(a + m) * (a + b + m) * x / ((a + 2.0 * m) * (a + 2.0 * m + 1.0))
                               : m * (b - m) * x / ((a + 2.0 * m - 1.0) * (a + 2.0 * m));
    }
    d = 1.0 + numerator * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + numerator / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double delta = c * d;
    f *= delta;
    if (std::fabs(delta - 1.0) < kEps) return f;
  }
  std::ostringstream msg;
  msg << "regularized_incomplete_beta: continued fraction did not converge for a = " << a << ", b = " << b
      << ", x = " << x;
  throw std::runtime_error(msg.str());
}

// I_x(a, b) and 1 - I_x(a, b), each accurate where it is small. y = 1 - x is passed by callers that have
// it without cancellation (the F and t tails). The prefactor x^a y^b / (a B(a, b)) is taken in logs.
struct BetaPair {
  double lower;  // I_x(a, b)
  double upper;  // 1 - I_x(a, b)
};

// delta(z) = ln Gamma(z) - [(z - 1/2) ln z - z + ln(2 pi) / 2], the remainder of Stirling's formula.
// For z >= 10 from its asymptotic series sum_n B_2n / (2n (2n-1) z^(2n-1)) (Bernoulli numbers B_2 .. B_14;
// the first omitted term is below 1e-16 at z = 10); below 10 from std::lgamma, whose value is small there.
double stirling_remainder(double z) {
  constexpr double kHalfLog2Pi = 0.91893853320467274178;  // ln(2 pi) / 2
  if (z < 10.0) return std::lgamma(z) - ((z - 0.5) * std::log(z) - z + kHalfLog2Pi);
  const double w = 1.0 / (z * z);
  // B_2/2 = 1/12, B_4/12 = -1/360, B_6/30 = 1/1260, B_8/56 = -1/1680, B_10/90 = 1/1188,
  // B_12/132 = -691/360360, B_14/182 = 1/156
  return (1.0 / 12.0 +
          w * (-1.0 / 360.0 +
               w * (1.0 / 1260.0 + w * (-1.0 / 1680.0 + w * (1.0 / 1188.0 + w * (-691.0 / 360360.0 + w / 156.0)))))) /
         z;
}

// a ln(c x / a), with excess = c x - a: by log1p near c x = a (where the ratio's digits are in excess),
// else from the ratio itself (log1p(excess / a) would lose a tiny x in 1 + excess / a).
double scaled_log_ratio(double a, double c, double x, double excess) {
  if (std::fabs(excess) < 0.5 * a) return a * std::log1p(excess / a);
  const double ratio = x * (c / a);
  if (std::isfinite(ratio) && ratio > std::numeric_limits<double>::min()) return a * std::log(ratio);
  return a * (std::log(x) + std::log1p((c - a) / a));
}

// ln( x^a y^b / B(a, b) ), y = 1 - x. With Stirling's formula for the three Gammas of B(a, b) the large
// parts cancel analytically:
//   ln B = a ln(a/c) + b ln(b/c) + (1/2) ln(c / (a b)) + ln(2 pi)/2 + delta(a) + delta(b) - delta(c),  c = a+b
//   a ln x - a ln(a/c) = a log1p((c x - a) / a),  c x - a = b x - a y   (and the same for b, y)
// so the result keeps full relative precision for large a and b, where lgamma(a) + lgamma(b) - lgamma(c)
// would lose the digits of its cancellation (measured: I_0.5(30, 30) off by 2.4e-14 that way).
double log_beta_prefactor(double a, double b, double x, double y) {
  constexpr double kHalfLog2Pi = 0.91893853320467274178;
  const double c = a + b;
  const double excess = b * x - a * y;  // c x - a = -(c y - b)
  const double power_terms = scaled_log_ratio(a, c, x, excess) + scaled_log_ratio(b, c, y, -excess);
  const double gamma_terms =
      0.5 * std::log(a / c * b) - kHalfLog2Pi - stirling_remainder(a) - stirling_remainder(b) + stirling_remainder(c);
  return power_terms + gamma_terms;
}

BetaPair incomplete_beta_pair(double a, double b, double x, double y) {
  if (x <= 0.0) return {0.0, 1.0};
  if (y <= 0.0) return {1.0, 0.0};
  const double log_prefactor = log_beta_prefactor(a, b, x, y);  // symmetric in (a, x) <-> (b, y)
  if (x < (a + 1.0) / (a + b + 2.0)) {
    const double lower = std::exp(log_prefactor - std::log(a)) * incomplete_beta_fraction(a, b, x);
    return {lower, 1.0 - lower};
  }
  // I_x(a, b) = 1 - I_y(b, a)
  const double upper = std::exp(log_prefactor - std::log(b)) * incomplete_beta_fraction(b, a, y);
  return {1.0 - upper, upper};
}

BetaPair checked_beta_pair(double a, double b, double x, const char* function) {
  require(a > 0.0, function, "needs a > 0", a);
  require(b > 0.0, function, "needs b > 0", b);
  require(x >= 0.0 && x <= 1.0, function, "needs 0 <= x <= 1", x);
  return incomplete_beta_pair(a, b, x, 1.0 - x);
}

// P(T > t) for Student's t.
double student_t_upper(double t, double df) {
  const double t2 = t * t;
  // two_sided = P(|T| > |t|) = I_(df/(df+t^2))(df/2, 1/2); both arguments formed without cancellation.
  const double two_sided =
      std::isinf(t2) ? 0.0 : incomplete_beta_pair(0.5 * df, 0.5, df / (df + t2), t2 / (df + t2)).lower;
  return t > 0.0 ? 0.5 * two_sided : 1.0 - 0.5 * two_sided;
}

// P(F <= x) and P(F > x), each from its own incomplete beta.
BetaPair f_pair(double x, double d1, double d2) {
  if (x <= 0.0) return {0.0, 1.0};
  if (std::isinf(x)) return {1.0, 0.0};
  const double u = d1 * x;
  return incomplete_beta_pair(0.5 * d1, 0.5 * d2, u / (u + d2), d2 / (u + d2));
}

// The x > 0 with g(x) = target, for g monotone on (0, inf): increasing (a CDF) or decreasing (a tail).
// The root is bracketed by doubling or halving from 1, then bisected until the bracket is a few ulps
// wide, so the answer has full relative precision whether it is 1e-20 or 1e20. Robust for any monotone
// g; about 60 evaluations.
template <class G>
double solve_monotone(G g, double target, bool increasing) {
  auto below_root = [&](double x) { return increasing ? g(x) < target : g(x) > target; };
  double lo = 1.0, hi = 1.0;
  if (below_root(1.0)) {
    while (below_root(hi)) {
      lo = hi;
      hi *= 2.0;
      if (hi > 1e300) return std::numeric_limits<double>::infinity();
    }
  } else {
    while (!below_root(lo)) {
      hi = lo;
      lo *= 0.5;
      if (lo < 1e-300) return 0.0;
    }
  }
  // now below_root(lo) and !below_root(hi), hi = 2 lo
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi || hi - lo <= 2.0 * std::numeric_limits<double>::epsilon() * hi) break;
    (below_root(mid) ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

double regularized_incomplete_beta(double a, double b, double x) {
  if (std::isnan(a) || std::isnan(b) || std::isnan(x)) return kNaN;
  return checked_beta_pair(a, b, x, "regularized_incomplete_beta").lower;
}

double regularized_incomplete_beta_complement(double a, double b, double x) {
  if (std::isnan(a) || std::isnan(b) || std::isnan(x)) return kNaN;
  return checked_beta_pair(a, b, x, "regularized_incomplete_beta_complement").upper;
}

double student_t_cdf(double t, double df) {
  if (std::isnan(t) || std::isnan(df)) return kNaN;
  require(df > 0.0, "student_t_cdf", "needs df > 0", df);
  if (t == 0.0) return 0.5;
  return t > 0.0 ? 1.0 - student_t_upper(t, df) : student_t_upper(-t, df);
}

double student_t_quantile(double p, double df) {
  if (std::isnan(p) || std::isnan(df)) return kNaN;
  require(df > 0.0, "student_t_quantile", "needs df > 0", df);
  require(p > 0.0 && p < 1.0, "student_t_quantile", "needs 0 < p < 1", p);
  if (p == 0.5) return 0.0;
  // Symmetric: solve the upper tail P(T > t) = min(p, 1 - p) for t > 0 (1 - p is exact for p > 0.5).
  const double tail = p < 0.5 ? p : 1.0 - p;
  const double t = solve_monotone([df](double x) { return student_t_upper(x, df); }, tail, false);
  return p < 0.5 ? -t : t;
}

double f_cdf(double x, double d1, double d2) {
  if (std::isnan(x) || std::isnan(d1) || std::isnan(d2)) return kNaN;
  require(d1 > 0.0, "f_cdf", "needs d1 > 0", d1);
  require(d2 > 0.0, "f_cdf", "needs d2 > 0", d2);
  return f_pair(x, d1, d2).lower;
}

double f_survival(double x, double d1, double d2) {
  if (std::isnan(x) || std::isnan(d1) || std::isnan(d2)) return kNaN;
  require(d1 > 0.0, "f_survival", "needs d1 > 0", d1);
  require(d2 > 0.0, "f_survival", "needs d2 > 0", d2);
  return f_pair(x, d1, d2).upper;
}

double f_quantile(double p, double d1, double d2) {
  if (std::isnan(p) || std::isnan(d1) || std::isnan(d2)) return kNaN;
  require(d1 > 0.0, "f_quantile", "needs d1 > 0", d1);
  require(d2 > 0.0, "f_quantile", "needs d2 > 0", d2);
  require(p > 0.0 && p < 1.0, "f_quantile", "needs 0 < p < 1", p);
  // Solve on whichever tail is the smaller, so that its digits are kept.
  if (p <= 0.5) return solve_monotone([=](double x) { return f_pair(x, d1, d2).lower; }, p, true);
  return solve_monotone([=](double x) { return f_pair(x, d1, d2).upper; }, 1.0 - p, false);
}

double f_critical(double alpha, double d1, double d2) {
  if (std::isnan(alpha) || std::isnan(d1) || std::isnan(d2)) return kNaN;
  require(d1 > 0.0, "f_critical", "needs d1 > 0", d1);
  require(d2 > 0.0, "f_critical", "needs d2 > 0", d2);
  require(alpha > 0.0 && alpha < 1.0, "f_critical", "needs 0 < alpha < 1", alpha);
  if (alpha >= 0.5) return solve_monotone([=](double x) { return f_pair(x, d1, d2).lower; }, 1.0 - alpha, true);
  return solve_monotone([=](double x) { return f_pair(x, d1, d2).upper; }, alpha, false);
}

double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

double normal_quantile(double p) {
  if (std::isnan(p)) return kNaN;
  require(p > 0.0 && p < 1.0, "normal_quantile", "needs 0 < p < 1", p);
  if (p == 0.5) return 0.0;
  // Symmetric: solve the upper tail erfc(z / sqrt 2) / 2 = min(p, 1 - p) for z > 0.
  const double tail = p < 0.5 ? p : 1.0 - p;
  const double z = solve_monotone([](double x) { return 0.5 * std::erfc(x / std::sqrt(2.0)); }, tail, false);
  return p < 0.5 ? -z : z;
}

}  // namespace spudsim
