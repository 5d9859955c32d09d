#include "stats/statistics.h"

// Boost.Math (Debian's libboost-dev, headers only) evaluates the distributions: a well-kept library
// instead of the continued fractions and root solvers written here before, which it replaces with the
// same accuracy (tests/stats pins the values against mpmath). The argument checks stay ours, so a bad
// argument is the std::invalid_argument naming the function it always was, never Boost's domain_error.
#include <boost/math/distributions/fisher_f.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <boost/math/special_functions/beta.hpp>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace spudsim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Arguments are checked before Boost sees them; an overflow (a quantile of p within an ulp of 1) is inf.
using Policy =
    boost::math::policies::policy<boost::math::policies::overflow_error<boost::math::policies::ignore_error>>;
using StudentT = boost::math::students_t_distribution<double, Policy>;
using FisherF = boost::math::fisher_f_distribution<double, Policy>;
using Normal = boost::math::normal_distribution<double, Policy>;

void require(bool ok, const char* function, const char* what, double value) {
  if (ok) return;
  std::ostringstream msg;
  msg << function << ": " << what << ", got " << value;
  throw std::invalid_argument(msg.str());
}

void require_beta(double a, double b, double x, const char* function) {
  require(a > 0.0, function, "needs a > 0", a);
  require(b > 0.0, function, "needs b > 0", b);
  require(x >= 0.0 && x <= 1.0, function, "needs 0 <= x <= 1", x);
}

void require_f(double d1, double d2, const char* function) {
  require(d1 > 0.0, function, "needs d1 > 0", d1);
  require(d2 > 0.0, function, "needs d2 > 0", d2);
}

}  // namespace

double regularized_incomplete_beta(double a, double b, double x) {
  if (std::isnan(a) || std::isnan(b) || std::isnan(x)) return kNaN;
  require_beta(a, b, x, "regularized_incomplete_beta");
  return boost::math::ibeta(a, b, x, Policy());
}

double regularized_incomplete_beta_complement(double a, double b, double x) {
  if (std::isnan(a) || std::isnan(b) || std::isnan(x)) return kNaN;
  require_beta(a, b, x, "regularized_incomplete_beta_complement");
  return boost::math::ibetac(a, b, x, Policy());
}

double student_t_cdf(double t, double df) {
  if (std::isnan(t) || std::isnan(df)) return kNaN;
  require(df > 0.0, "student_t_cdf", "needs df > 0", df);
  if (std::isinf(t)) return t > 0.0 ? 1.0 : 0.0;
  return boost::math::cdf(StudentT(df), t);
}

double student_t_quantile(double p, double df) {
  if (std::isnan(p) || std::isnan(df)) return kNaN;
  require(df > 0.0, "student_t_quantile", "needs df > 0", df);
  require(p > 0.0 && p < 1.0, "student_t_quantile", "needs 0 < p < 1", p);
  return boost::math::quantile(StudentT(df), p);
}

double f_cdf(double x, double d1, double d2) {
  if (std::isnan(x) || std::isnan(d1) || std::isnan(d2)) return kNaN;
  require_f(d1, d2, "f_cdf");
  if (x <= 0.0) return 0.0;
  if (std::isinf(x)) return 1.0;
  return boost::math::cdf(FisherF(d1, d2), x);
}

double f_survival(double x, double d1, double d2) {
  if (std::isnan(x) || std::isnan(d1) || std::isnan(d2)) return kNaN;
  require_f(d1, d2, "f_survival");
  if (x <= 0.0) return 1.0;
  if (std::isinf(x)) return 0.0;
  return boost::math::cdf(boost::math::complement(FisherF(d1, d2), x));  // its own tail: p-values keep digits
}

double f_quantile(double p, double d1, double d2) {
  if (std::isnan(p) || std::isnan(d1) || std::isnan(d2)) return kNaN;
  require_f(d1, d2, "f_quantile");
  require(p > 0.0 && p < 1.0, "f_quantile", "needs 0 < p < 1", p);
  return boost::math::quantile(FisherF(d1, d2), p);
}

double f_critical(double alpha, double d1, double d2) {
  if (std::isnan(alpha) || std::isnan(d1) || std::isnan(d2)) return kNaN;
  require_f(d1, d2, "f_critical");
  require(alpha > 0.0 && alpha < 1.0, "f_critical", "needs 0 < alpha < 1", alpha);
  return boost::math::quantile(boost::math::complement(FisherF(d1, d2), alpha));  // alpha keeps its digits
}

double normal_cdf(double x) {
  if (std::isnan(x)) return kNaN;
  if (std::isinf(x)) return x > 0.0 ? 1.0 : 0.0;
  return boost::math::cdf(Normal(0.0, 1.0), x);
}

double normal_quantile(double p) {
  if (std::isnan(p)) return kNaN;
  require(p > 0.0 && p < 1.0, "normal_quantile", "needs 0 < p < 1", p);
  return boost::math::quantile(Normal(0.0, 1.0), p);
}

}  // namespace spudsim
