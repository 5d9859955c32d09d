#include "experiments/calibration/gaussian_process.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

namespace spudsim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kLog2Pi = 1.8378770664093453;
// Nelder-Mead iterations per start: 100 per parameter, a few hundred for the usual two to four design
// parameters.
constexpr int kIterationsPerParameter = 100;

// A uniform draw in [0, 1) from the raw 64 bits: std::uniform_real_distribution is free to differ between
// standard libraries, the engine is not.
double uniform01(std::mt19937_64& rng) { return double(rng() >> 11) * 0x1.0p-53; }

// The process conditioned on the data for one set of hyperparameters, in standardised units.
struct Conditioned {
  bool ok = false;
  Eigen::LLT<Eigen::MatrixXd> llt;
  Eigen::VectorXd alpha, kinv_one;
  double one_kinv_one = 1.0, mean = 0.0, log_likelihood = -kInf;
};

// theta = (log l_1 .. log l_d, log signal variance, log nugget).
Conditioned condition(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, const Eigen::VectorXd& known_noise,
                      const Eigen::VectorXd& theta) {
  const Eigen::Index n = x.rows(), d = x.cols();
  const Eigen::RowVectorXd inverse_scale = (-theta.head(d).array()).exp().matrix().transpose();
  const double signal = std::exp(theta(d)), nugget = std::exp(theta(d + 1));
  // Scaled points as columns, so that each point's coordinates are contiguous in the innermost loop.
  const Eigen::MatrixXd xs = (x.array().rowwise() * inverse_scale.array()).matrix().transpose();
  Eigen::MatrixXd k(n, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const double* b = xs.col(j).data();
    for (Eigen::Index i = j + 1; i < n; ++i) {
      const double* a = xs.col(i).data();
      double r2 = 0.0;
      for (Eigen::Index c = 0; c < d; ++c) r2 += (a[c] - b[c]) * (a[c] - b[c]);
      k(i, j) = k(j, i) = signal * std::exp(-0.5 * r2);
    }
    k(j, j) = signal + known_noise(j) + nugget;
  }
  // Jitter keeps a near-interpolating fit factorisable; it grows only when the factorisation fails.
  Conditioned c;
  double added = 0.0;
  for (double jitter = 1e-10 * signal; jitter <= 1e-4 * signal; jitter *= 100.0) {
    k.diagonal().array() += jitter - added;
    added = jitter;
    c.llt.compute(k);
    if (c.llt.info() == Eigen::Success) break;
  }
  if (c.llt.info() != Eigen::Success) return c;
  // Generalised least squares for the constant: its closed form given K, so the search is over the kernel.
  c.kinv_one = c.llt.solve(Eigen::VectorXd::Ones(n));
  c.one_kinv_one = c.kinv_one.sum();
  c.mean = c.kinv_one.dot(y) / c.one_kinv_one;
  c.alpha = c.llt.solve((y.array() - c.mean).matrix());
  const double log_det = 2.0 * c.llt.matrixLLT().diagonal().array().log().sum();
  c.log_likelihood = -0.5 * (y.array() - c.mean).matrix().dot(c.alpha) - 0.5 * log_det - 0.5 * double(n) * kLog2Pi;
  c.ok = std::isfinite(c.log_likelihood) && c.one_kinv_one > 0.0;
  return c;
}

// Nelder-Mead (standard coefficients: reflect 1, expand 2, contract 1/2, shrink 1/2), every trial point
// clamped into the box [lo, hi]: no gradients to keep right, and the box keeps it away from the degenerate
// corners (zero length scale, zero noise). Returns the best vertex; `best` gets its value.
Eigen::VectorXd nelder_mead(const std::function<double(const Eigen::VectorXd&)>& f, const Eigen::VectorXd& start,
                            const Eigen::VectorXd& lo, const Eigen::VectorXd& hi, int iterations, double& best) {
  const Eigen::Index p = start.size();
  auto clamp = [&](Eigen::VectorXd v) { return Eigen::VectorXd(v.cwiseMax(lo).cwiseMin(hi)); };
  std::vector<Eigen::VectorXd> simplex(p + 1, clamp(start));
  for (Eigen::Index i = 0; i < p; ++i) {
    // A unit step in log space (a factor e); backwards where the box stops it.
    simplex[i + 1](i) = simplex[0](i) + 1.0 <= hi(i) ? simplex[0](i) + 1.0 : simplex[0](i) - 1.0;
    simplex[i + 1] = clamp(simplex[i + 1]);
  }
  std::vector<double> value(p + 1);
  for (Eigen::Index i = 0; i <= p; ++i) value[i] = f(simplex[i]);
  std::vector<Eigen::Index> order(p + 1);
  for (int it = 0; it < iterations; ++it) {
    for (Eigen::Index i = 0; i <= p; ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) { return value[a] < value[b]; });
    const Eigen::Index best_i = order[0], worst = order[p], second = order[p - 1];
    double size = 0.0;
    for (Eigen::Index i = 1; i <= p; ++i)
      size = std::max(size, (simplex[order[i]] - simplex[best_i]).cwiseAbs().maxCoeff());
    // Converged: 1e-5 in log space is a thousandth of a per cent in the parameters, and 1e-8 in the log
    // likelihood far below anything that would change the emulator.
    if (size < 1e-5 && value[worst] - value[best_i] < 1e-8) break;
    Eigen::VectorXd centroid = Eigen::VectorXd::Zero(p);
    for (Eigen::Index i = 0; i < p; ++i) centroid += simplex[order[i]] / double(p);
    const Eigen::VectorXd reflected = clamp(centroid + (centroid - simplex[worst]));
    const double f_reflected = f(reflected);
    if (f_reflected < value[best_i]) {
      const Eigen::VectorXd expanded = clamp(centroid + 2.0 * (centroid - simplex[worst]));
      const double f_expanded = f(expanded);
      if (f_expanded < f_reflected)
        simplex[worst] = expanded, value[worst] = f_expanded;
      else
        simplex[worst] = reflected, value[worst] = f_reflected;
      continue;
    }
    if (f_reflected < value[second]) {
      simplex[worst] = reflected, value[worst] = f_reflected;
      continue;
    }
    const bool outside = f_reflected < value[worst];
    const Eigen::VectorXd contracted =
        outside ? clamp(centroid + 0.5 * (reflected - centroid)) : clamp(centroid + 0.5 * (simplex[worst] - centroid));
    const double f_contracted = f(contracted);
    if (f_contracted < std::min(f_reflected, value[worst])) {
      simplex[worst] = contracted, value[worst] = f_contracted;
      continue;
    }
    for (Eigen::Index i = 1; i <= p; ++i) {
      simplex[order[i]] = clamp(simplex[best_i] + 0.5 * (simplex[order[i]] - simplex[best_i]));
      value[order[i]] = f(simplex[order[i]]);
    }
  }
  const Eigen::Index b = Eigen::Index(std::min_element(value.begin(), value.end()) - value.begin());
  best = value[b];
  return simplex[b];
}

void require_finite(double v, const std::string& what) {
  if (!std::isfinite(v)) throw std::invalid_argument("Gaussian process: " + what + " is not finite (NaN or infinite)");
}

}  // namespace

GaussianProcess GaussianProcess::fit(const std::vector<std::vector<double>>& x, const std::vector<double>& y,
                                     const std::vector<double>& known_noise, const GaussianProcessOptions& options) {
  const std::string where = "Gaussian process: ";
  if (x.size() != y.size())
    throw std::invalid_argument(where + std::to_string(x.size()) + " points but " + std::to_string(y.size()) +
                                " responses (sizes differ)");
  if (x.size() < 2) throw std::invalid_argument(where + "needs at least 2 points, got " + std::to_string(x.size()));
  if (!known_noise.empty() && known_noise.size() != y.size())
    throw std::invalid_argument(where + std::to_string(known_noise.size()) + " known noise variances for " +
                                std::to_string(y.size()) + " points (sizes differ)");
  if (x[0].empty()) throw std::invalid_argument(where + "the points have dimension 0");
  if (options.restarts < 1 || !(options.min_length_scale > 0.0) ||
      !(options.max_length_scale >= options.min_length_scale) || !(options.min_noise_fraction > 0.0))
    throw std::invalid_argument(where +
                                "options need restarts >= 1, 0 < min_length_scale <= max_length_scale "
                                "and min_noise_fraction > 0");
  const Eigen::Index n = Eigen::Index(x.size()), d = Eigen::Index(x[0].size());
  GaussianProcess gp;
  gp.x_.resize(n, d);
  Eigen::VectorXd yv(n), noise = Eigen::VectorXd::Zero(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::string at = "[" + std::to_string(i) + "]";
    if (Eigen::Index(x[i].size()) != d)
      throw std::invalid_argument(where + "point " + std::to_string(i) + " has " + std::to_string(x[i].size()) +
                                  " coordinates but point 0 has " + std::to_string(d) +
                                  " (every point needs the same dimension)");
    for (Eigen::Index j = 0; j < d; ++j)
      require_finite(gp.x_(i, j) = x[i][j], "x" + at + "[" + std::to_string(j) + "]");
    require_finite(yv(i) = y[i], "y" + at);
    if (!known_noise.empty()) {
      require_finite(noise(i) = known_noise[i], "known_noise" + at);
      if (noise(i) < 0.0)
        throw std::invalid_argument(where + "known_noise" + at + " = " + std::to_string(noise(i)) + " is negative");
    }
  }

  // Standardised y, so that the bounds and the starting point mean the same for every response. A
  // constant y keeps scale 1: there is no spread to divide by, and the fit then predicts the constant.
  const bool constant = (yv.array() == yv(0)).all();
  gp.offset_ = constant ? yv(0) : yv.mean();
  gp.scale_ = constant ? 1.0 : std::sqrt((yv.array() - gp.offset_).square().sum() / double(n - 1));
  const Eigen::VectorXd ys = (yv.array() - gp.offset_) / gp.scale_;
  const Eigen::VectorXd noise_s = noise / (gp.scale_ * gp.scale_);

  // The box, in log space. The signal variance may grow well past the data's (a long length scale with a
  // large variance is how this kernel makes a near-linear trend), and shrink to nearly nothing (a constant).
  const Eigen::Index p = d + 2;
  Eigen::VectorXd lo(p), hi(p);
  lo.head(d).setConstant(std::log(options.min_length_scale));
  hi.head(d).setConstant(std::log(options.max_length_scale));
  lo(d) = std::log(1e-6), hi(d) = std::log(1e4);
  lo(d + 1) = std::log(options.min_noise_fraction), hi(d + 1) = std::log(10.0);
  hi(d + 1) = std::max(hi(d + 1), lo(d + 1));

  auto objective = [&](const Eigen::VectorXd& theta) {
    const Conditioned c = condition(gp.x_, ys, noise_s, theta);
    return c.ok ? -c.log_likelihood : kInf;
  };
  // The first start at plain defaults (length 0.3 of the cube, the data's variance, a 1 % nugget); the
  // others spread over the plausible part of the box: a start at a very long or very short length scale
  // sits on a likelihood plateau.
  std::mt19937_64 rng(options.seed);
  const double log_l_lo = std::max(lo(0), std::log(0.05)), log_l_hi = std::min(hi(0), std::log(2.0));
  Eigen::VectorXd best_theta;
  double best_value = kInf;
  for (int r = 0; r < options.restarts; ++r) {
    Eigen::VectorXd start(p);
    if (r == 0) {
      start.head(d).setConstant(std::log(0.3));
      start(d) = 0.0;
      start(d + 1) = std::log(1e-2);
    } else {
      for (Eigen::Index j = 0; j < d; ++j) start(j) = log_l_lo + (log_l_hi - log_l_lo) * uniform01(rng);
      start(d) = std::log(0.1) + std::log(100.0) * uniform01(rng);
      start(d + 1) = lo(d + 1) + (std::min(hi(d + 1), std::log(0.3)) - lo(d + 1)) * uniform01(rng);
    }
    double value = kInf;
    const Eigen::VectorXd theta = nelder_mead(objective, start, lo, hi, kIterationsPerParameter * int(p), value);
    if (value < best_value || best_theta.size() == 0) best_value = value, best_theta = theta;
  }

  Conditioned c = condition(gp.x_, ys, noise_s, best_theta);
  if (!c.ok) throw std::runtime_error(where + "no hyperparameters gave a factorisable covariance");
  gp.length_scales_.resize(std::size_t(d));
  for (Eigen::Index j = 0; j < d; ++j) gp.length_scales_[std::size_t(j)] = std::exp(best_theta(j));
  gp.inverse_length_scales_ = (-best_theta.head(d).array()).exp().matrix().transpose();
  gp.signal_variance_std_ = std::exp(best_theta(d));
  gp.nugget_std_ = std::exp(best_theta(d + 1));
  gp.mean_std_ = c.mean;
  gp.llt_ = std::move(c.llt);
  gp.alpha_ = std::move(c.alpha);
  gp.kinv_one_ = std::move(c.kinv_one);
  gp.one_kinv_one_ = c.one_kinv_one;
  // Back to y's units: the density of y = offset + scale y' carries the Jacobian scale^-n.
  gp.log_marginal_likelihood_ = c.log_likelihood - double(n) * std::log(gp.scale_);
  return gp;
}

GaussianProcessPrediction GaussianProcess::predict(const std::vector<double>& point) const {
  if (point.size() != dimension())
    throw std::invalid_argument("Gaussian process: a point of " + std::to_string(point.size()) +
                                " coordinates, but the process has dimension " + std::to_string(dimension()));
  Eigen::RowVectorXd xs(x_.cols());
  for (Eigen::Index j = 0; j < x_.cols(); ++j) {
    require_finite(point[std::size_t(j)], "prediction point[" + std::to_string(j) + "]");
    xs(j) = point[std::size_t(j)] * inverse_length_scales_(j);
  }
  Eigen::VectorXd k(x_.rows());
  for (Eigen::Index i = 0; i < x_.rows(); ++i)
    k(i) = signal_variance_std_ * std::exp(-0.5 * (x_.row(i).cwiseProduct(inverse_length_scales_) - xs).squaredNorm());
  const Eigen::VectorXd v = llt_.matrixL().solve(k);
  // The mean constant's own uncertainty: (1 - 1'K^-1 k)^2 / (1'K^-1 1), R&W eq 2.42.
  const double u = 1.0 - kinv_one_.dot(k);
  const double variance = std::max(0.0, signal_variance_std_ - v.squaredNorm() + u * u / one_kinv_one_);
  return {offset_ + scale_ * (mean_std_ + k.dot(alpha_)), variance * scale_ * scale_};
}

std::vector<double> GaussianProcess::leave_one_out_residuals() const {
  // With P = K^-1 - K^-1 1 1' K^-1 / (1' K^-1 1), the left-out error is (P y)_i / P_ii with variance 1 / P_ii
  // (R&W eq 5.12 when the mean is known), and P y = alpha; standardised units cancel.
  const Eigen::Index n = x_.rows();
  const Eigen::VectorXd kinv_diag = llt_.solve(Eigen::MatrixXd::Identity(n, n)).diagonal();
  std::vector<double> r(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    const double p_ii = kinv_diag(i) - kinv_one_(i) * kinv_one_(i) / one_kinv_one_;
    r[std::size_t(i)] = p_ii > 0.0 ? alpha_(i) / std::sqrt(p_ii) : 0.0;
  }
  return r;
}

std::vector<double> main_effect_indices(const GaussianProcess& gp, int grid, int samples, std::uint64_t seed) {
  if (grid < 2 || samples < 1)
    throw std::invalid_argument("main effects: need grid >= 2 and samples >= 1, got grid " + std::to_string(grid) +
                                ", samples " + std::to_string(samples));
  const std::size_t d = gp.dimension();
  std::mt19937_64 rng(seed);
  // The base points, a Latin hypercube (each coordinate once in each of `samples` strata): for a nearly
  // additive f that makes Var(f) close to exact, where independent draws would miss it by ~sqrt(2 / samples).
  const std::size_t m = static_cast<std::size_t>(samples);
  std::vector<std::vector<double>> base(m, std::vector<double>(d));
  std::vector<std::size_t> strata(m);
  for (std::size_t j = 0; j < d; ++j) {
    for (std::size_t k = 0; k < m; ++k) strata[k] = k;
    for (std::size_t k = m - 1; k > 0; --k) std::swap(strata[k], strata[rng() % (k + 1)]);
    for (std::size_t k = 0; k < m; ++k) base[k][j] = (double(strata[k]) + uniform01(rng)) / double(m);
  }
  // The same base points at every grid value (common random numbers): the part of f that does not depend
  // on x_i then averages to the same number at each value, and adds nothing to the variance across them.
  // The grid values are the midpoints of `grid` equal strata, so every block of evaluations is a uniform
  // design and Var(f) pools all of them (sums about the mean constant, which is close to f's mean).
  const double shift = gp.mean_constant();
  double sum = 0.0, sum_sq = 0.0;
  std::vector<double> s(d, 0.0), conditional(static_cast<std::size_t>(grid));
  for (std::size_t i = 0; i < d; ++i) {
    for (int g = 0; g < grid; ++g) {
      double block = 0.0;
      for (auto point : base) {
        point[i] = (g + 0.5) / grid;
        const double f = gp.predict(point).mean - shift;
        block += f, sum += f, sum_sq += f * f;
      }
      conditional[std::size_t(g)] = block / samples;
    }
    double c_mean = 0.0, c_var = 0.0;
    for (const double c : conditional) c_mean += c / grid;
    for (const double c : conditional) c_var += (c - c_mean) * (c - c_mean) / grid;
    s[i] = c_var;
  }
  const double count = double(d) * grid * samples;
  const double total = sum_sq / count - (sum / count) * (sum / count);
  for (double& si : s) si = total > 0.0 ? std::clamp(si / total, 0.0, 1.0) : 0.0;
  return s;
}

}  // namespace spudsim
