#pragma once
// A Gaussian-process emulator of a simulation response over the design's unit cube (Rasmussen & Williams,
// Gaussian Processes for Machine Learning, 2006, ch. 2 and 5): runs are dear, so a calibration has tens of
// points, and an interpolator with its own error bar says where the response is known and where another run
// would pay. Constant mean, squared-exponential kernel with a length scale per parameter (a long one says the
// parameter barely matters), a fitted nugget over each point's known variance; hyperparameters by maximum
// likelihood from several seeded starts (the likelihood is often multimodal), so a refit is the same anywhere.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Dense>

namespace spudsim {

struct GaussianProcessOptions {
  // Nelder-Mead starts of the hyperparameter search (the first at the defaults, the rest drawn from `seed`).
  int restarts = 8;
  std::uint64_t seed = 1;  // the restarts' draws (std::mt19937_64, so results are the same on every machine)
  // In the unit cube's units; bounds keep the search away from degenerate fits.
  double min_length_scale = 0.02;
  double max_length_scale = 20.0;
  double min_noise_fraction = 1e-6;  // fitted nugget's lower bound, as a fraction of the data's variance
};

struct GaussianProcessPrediction {
  double mean = 0.0;
  double variance = 0.0;  // of the latent function (the emulator's uncertainty), without the observation noise
};

class GaussianProcess {
 public:
  // x: n points, each of d coordinates (the design scaled to [0, 1]^d); y: n responses; known_noise: n
  // variances of each y (e.g. the replicate variance of a mean; empty = all 0). Constant mean (estimated by
  // generalised least squares, i.e. the closed form given the kernel), squared-exponential kernel with one
  // length scale per coordinate (ARD), signal variance, plus a fitted homogeneous nugget added to known_noise.
  // Hyperparameters (log length scales, log signal variance, log nugget) maximise the log marginal
  // likelihood (Nelder-Mead in log space within the bounds, `restarts` starts; best kept).
  // Throws std::invalid_argument (naming what is wrong) for n < 2, ragged x, d = 0, sizes that differ,
  // a non-finite value, or a negative known_noise. If y is constant, fit still works (signal variance at
  // its floor) and predicts that constant.
  static GaussianProcess fit(const std::vector<std::vector<double>>& x, const std::vector<double>& y,
                             const std::vector<double>& known_noise = {}, const GaussianProcessOptions& options = {});

  // The posterior of the latent function at `point`; its variance includes the constant mean's
  // uncertainty (R&W eq 2.42 with a vague prior on the mean). Throws std::invalid_argument for a point of
  // the wrong dimension.
  GaussianProcessPrediction predict(const std::vector<double>& point) const;

  const std::vector<double>& length_scales() const { return length_scales_; }
  double signal_variance() const { return signal_variance_std_ * scale_ * scale_; }
  double nugget() const { return nugget_std_ * scale_ * scale_; }  // the fitted homogeneous noise variance
  double mean_constant() const { return offset_ + scale_ * mean_std_; }
  double log_marginal_likelihood() const { return log_marginal_likelihood_; }  // of y, in y's units
  // Leave-one-out standardised residuals (y_i - mu_{-i}) / sqrt(var_{-i} + noise_i), by the closed form
  // (R&W eq 5.12, with the mean constant re-estimated without point i: Dubrule 1983), for checking the
  // emulator: about 95 % should lie within +-2.
  std::vector<double> leave_one_out_residuals() const;
  std::size_t dimension() const { return std::size_t(x_.cols()); }

 private:
  GaussianProcess() = default;

  Eigen::MatrixXd x_;  // n x d training points
  std::vector<double> length_scales_;
  Eigen::RowVectorXd inverse_length_scales_;
  // Standardised units (y' = (y - offset_) / scale_) from here on.
  double offset_ = 0.0, scale_ = 1.0;
  double signal_variance_std_ = 0.0, nugget_std_ = 0.0;
  double mean_std_ = 0.0;            // the GLS constant
  Eigen::LLT<Eigen::MatrixXd> llt_;  // of K = k(X, X) + diag(known noise + nugget + jitter)
  Eigen::VectorXd alpha_;            // K^-1 (y - mean)
  Eigen::VectorXd kinv_one_;         // K^-1 1
  double one_kinv_one_ = 1.0;        // 1' K^-1 1
  double log_marginal_likelihood_ = 0.0;
};

// First-order (main-effect) sensitivity indices of the GP's mean over the unit cube, uniform inputs:
// S_i = Var_{x_i}( E[f | x_i] ) / Var(f), estimated with `grid` values of x_i each averaged over `samples`
// points drawn from `seed` (a Latin hypercube, std::mt19937_64), Var(f) from the same draws. Returns d
// values in [0, 1] (0 for all when Var(f) is 0). Throws std::invalid_argument for grid < 2 or samples < 1.
std::vector<double> main_effect_indices(const GaussianProcess& gp, int grid = 21, int samples = 256,
                                        std::uint64_t seed = 1);

}  // namespace spudsim
