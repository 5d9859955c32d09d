#include "experiments/calibration/device_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "experiments/calibration/device_targets.h"

namespace spudsim {

namespace {

constexpr std::size_t kConsistentKept = 200;  // the draws not ruled out that a report lists

double mean_of(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / double(v.size());
}

double sd_of(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  const double m = mean_of(v);
  double ss = 0.0;
  for (double x : v) ss += (x - m) * (x - m);
  return std::sqrt(ss / double(v.size() - 1));
}

// The response of a point at an output, if it has runs there.
bool response_of(const PointResponse& p, const CampaignOutput& o, double& y) {
  const LevelResponse& lr = p.levels[o.level];
  const auto it = lr.mean.find(o.target);
  if (lr.runs == 0 || it == lr.mean.end()) return false;
  y = it->second;
  return true;
}

// A draw made realisable: integer parameters (teeth) rounded, and the unit point moved to match, so that
// the emulators are asked about a design that can be run.
DesignPoint realisable(const DeviceCampaign& c, DesignPoint unit) {
  for (std::size_t i = 0; i < unit.size(); ++i) {
    const CampaignParameter& q = c.parameters[i];
    if (q.integer) unit[i] = (std::round(q.low + unit[i] * (q.high - q.low)) - q.low) / (q.high - q.low);
  }
  return unit;
}

std::vector<double> parameter_values(const DeviceCampaign& c, const DesignPoint& unit) {
  std::vector<double> v;
  for (std::size_t i = 0; i < unit.size(); ++i)
    v.push_back(c.parameters[i].low + unit[i] * (c.parameters[i].high - c.parameters[i].low));
  return v;
}

}  // namespace

std::vector<CampaignOutput> fitted_outputs(const DeviceCampaign& c) {
  std::vector<CampaignOutput> out;
  for (std::size_t l = 0; l < c.levels.size(); ++l)
    if (!c.levels[l].held_out)
      for (const auto& [name, paper] : c.levels[l].targets) out.push_back({l, name, paper});
  return out;
}

ElementaryEffects screening_effects(const DeviceCampaign& c, const std::vector<PointResponse>& screening) {
  const int d = int(c.parameters.size());
  const auto trajectories =
      morris_trajectories(c.design.screening_trajectories, d, c.design.screening_grid, c.design.seed);
  if (screening.size() != trajectories.size() * std::size_t(d + 1))
    throw std::invalid_argument("screening_effects: " + std::to_string(screening.size()) + " responses for " +
                                std::to_string(trajectories.size() * std::size_t(d + 1)) + " screening points");
  ElementaryEffects e;
  e.outputs = fitted_outputs(c);
  e.score.assign(static_cast<std::size_t>(d), 0.0);
  e.feasibility.assign(std::size_t(d), 0.0);
  std::vector<int> feasibility_steps(std::size_t(d), 0);
  for (std::size_t t = 0; t < trajectories.size(); ++t)
    for (int k = 0; k < d; ++k) {
      const std::size_t at = t * std::size_t(d + 1) + std::size_t(k);
      const std::size_t i = std::size_t(trajectories[t].moved[std::size_t(k)]);
      e.feasibility[i] += std::fabs(double(screening[at + 1].feasible) - double(screening[at].feasible)) /
                          std::fabs(trajectories[t].step[std::size_t(k)]);
      ++feasibility_steps[i];
    }
  for (int i = 0; i < d; ++i)
    if (feasibility_steps[std::size_t(i)] > 0) e.feasibility[std::size_t(i)] /= feasibility_steps[std::size_t(i)];
  for (const PointResponse& p : screening)
    if (!p.feasible) e.infeasible.push_back(p.point.name + ": " + p.infeasible);
  for (const CampaignOutput& o : e.outputs) {
    std::vector<std::vector<double>> effects(static_cast<std::size_t>(d));
    std::vector<double> all;
    for (std::size_t t = 0; t < trajectories.size(); ++t) {
      const std::size_t first = t * std::size_t(d + 1);
      for (int k = 0; k <= d; ++k) {
        double y = 0.0;
        if (response_of(screening[first + std::size_t(k)], o, y)) all.push_back(y);
      }
      for (int k = 0; k < d; ++k) {
        double y0 = 0.0, y1 = 0.0;
        if (!response_of(screening[first + std::size_t(k)], o, y0) ||
            !response_of(screening[first + std::size_t(k) + 1], o, y1))
          continue;  // a run that failed breaks this step only
        effects[std::size_t(trajectories[t].moved[std::size_t(k)])].push_back((y1 - y0) /
                                                                              trajectories[t].step[std::size_t(k)]);
      }
    }
    std::vector<double> mu_star(static_cast<std::size_t>(d)), sigma(static_cast<std::size_t>(d));
    std::vector<int> count(static_cast<std::size_t>(d));
    for (int i = 0; i < d; ++i) {
      const std::vector<double>& ee = effects[std::size_t(i)];
      double s = 0.0;
      for (double x : ee) s += std::fabs(x);
      mu_star[std::size_t(i)] = ee.empty() ? 0.0 : s / double(ee.size());
      sigma[std::size_t(i)] = sd_of(ee);
      count[std::size_t(i)] = int(ee.size());
    }
    const double scale = sd_of(all);
    if (scale > 0.0)
      for (int i = 0; i < d; ++i)
        e.score[std::size_t(i)] = std::max(e.score[std::size_t(i)], mu_star[std::size_t(i)] / scale);
    e.mu_star.push_back(mu_star);
    e.sigma.push_back(sigma);
    e.count.push_back(count);
    e.scale.push_back(scale);
  }
  return e;
}

std::vector<int> most_influential(const ElementaryEffects& e, int keep) {
  std::vector<int> order(e.score.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = int(i);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return e.score[std::size_t(a)] > e.score[std::size_t(b)]; });
  order.resize(std::min(order.size(), std::size_t(std::max(keep, 0))));
  std::sort(order.begin(), order.end());  // campaign order, for reports
  return order;
}

MatchedDesign evaluate_design(const DeviceCampaign& c, const std::vector<OutputEmulator>& emulators,
                              const GaussianProcess* feasibility, const DesignPoint& unit) {
  MatchedDesign m;
  m.unit = realisable(c, unit);
  m.values = parameter_values(c, m.unit);
  if (feasibility) m.feasibility = std::clamp(feasibility->predict(m.unit).mean, 0.0, 1.0);
  for (const OutputEmulator& em : emulators) {
    const TargetDefinition& t = *find_target(em.output.target);
    const int spoons = c.levels[em.output.level].spoons;
    const GaussianProcessPrediction g = em.gp.predict(m.unit);
    OutputPrediction p;
    p.output = em.output;
    p.mean = g.mean;
    p.emulator_sd = std::sqrt(std::max(0.0, g.variance));
    p.series_sd = std::sqrt(series_variance(t, g.mean, em.spoon_sd, spoons));
    p.implausibility = implausibility(t, em.output.paper, g.mean, em.spoon_sd, spoons, g.variance, em.discrepancy_sd);
    const SeriesInterval interval = series_interval(t, g.mean, em.spoon_sd, spoons, g.variance);
    p.lower = interval.lower;
    p.upper = interval.upper;
    m.log_likelihood += series_log_likelihood(t, em.output.paper, g.mean, em.spoon_sd, spoons);
    m.max_implausibility = std::max(m.max_implausibility, p.implausibility);
    m.predictions.push_back(p);
  }
  return m;
}

DeviceFit fit_device(const DeviceCampaign& c, const std::vector<PointResponse>& responses) {
  DeviceFit fit;
  for (const PointResponse& p : responses) {
    if (p.feasible)
      ++fit.feasible_points;
    else
      fit.infeasible.push_back(p.point.name + ": " + p.infeasible);
  }
  for (const CampaignOutput& o : fitted_outputs(c)) {
    std::vector<std::vector<double>> x;
    std::vector<double> y, noise, spoon_sd;
    for (const PointResponse& p : responses) {
      double v = 0.0;
      if (!response_of(p, o, v)) continue;
      x.push_back(p.point.unit);
      y.push_back(v);
      noise.push_back(p.levels[o.level].mean_var.at(o.target));
      spoon_sd.push_back(p.levels[o.level].spoon_sd);
    }
    if (x.size() < 3)
      throw std::runtime_error("level " + c.levels[o.level].name + ", target " + o.target + ": " +
                               std::to_string(x.size()) +
                               " designs with runs; an emulator needs at least 3 (run the screening or the "
                               "space-filling design first)");
    GaussianProcessOptions options;
    options.seed = c.design.seed;
    OutputEmulator em{o, int(x.size()), mean_of(spoon_sd), 0.0, {}, 0.0, GaussianProcess::fit(x, y, noise, options)};
    const auto d = c.matching.discrepancy.find(o.target);
    if (d != c.matching.discrepancy.end()) em.discrepancy_sd = d->second;
    em.sensitivity = main_effect_indices(em.gp, 21, 256, c.design.seed);
    const std::vector<double> loo = em.gp.leave_one_out_residuals();
    int within = 0;
    for (double r : loo) within += std::fabs(r) <= 2.0;
    em.loo_within_2 = loo.empty() ? 0.0 : double(within) / double(loo.size());
    fit.emulators.push_back(std::move(em));
  }

  // Feasibility, emulated where some design broke a rule (else every draw is feasible).
  std::optional<GaussianProcess> feasibility;
  if (fit.feasible_points < int(responses.size())) {
    std::vector<std::vector<double>> x;
    std::vector<double> y;
    for (const PointResponse& p : responses) {
      x.push_back(p.point.unit);
      y.push_back(p.feasible ? 1.0 : 0.0);
    }
    GaussianProcessOptions options;
    options.seed = c.design.seed;
    feasibility = GaussianProcess::fit(x, y, {}, options);
    fit.feasibility_emulated = true;
    const std::vector<double> loo = feasibility->leave_one_out_residuals();
    int within = 0;
    for (double r : loo) within += std::fabs(r) <= 2.0;
    fit.feasibility_loo_within_2 = loo.empty() ? 0.0 : double(within) / double(loo.size());
  }

  const int d = int(c.parameters.size());
  const auto draws = latin_hypercube(c.matching.samples, d, c.design.seed + 2000003, 1);
  fit.samples = int(draws.size());
  fit.consistent_low.assign(static_cast<std::size_t>(d), std::numeric_limits<double>::infinity());
  fit.consistent_high.assign(static_cast<std::size_t>(d), -std::numeric_limits<double>::infinity());
  MatchedDesign least_implausible;
  least_implausible.max_implausibility = std::numeric_limits<double>::infinity();
  std::vector<MatchedDesign> kept;
  for (const DesignPoint& u : draws) {
    MatchedDesign m = evaluate_design(c, fit.emulators, feasibility ? &*feasibility : nullptr, u);
    // The least implausible draw stands in when nothing is consistent: a feasible one if any is.
    const bool feasible = m.feasibility >= 0.5;
    const bool first_feasible = feasible && fit.feasible_draws == 0;
    if (first_feasible ||
        (feasible == (fit.feasible_draws > 0) && m.max_implausibility < least_implausible.max_implausibility))
      least_implausible = m;
    if (!feasible) continue;
    ++fit.feasible_draws;
    if (m.max_implausibility > c.matching.cutoff) continue;
    ++fit.not_ruled_out;
    for (int i = 0; i < d; ++i) {
      fit.consistent_low[std::size_t(i)] = std::min(fit.consistent_low[std::size_t(i)], m.values[std::size_t(i)]);
      fit.consistent_high[std::size_t(i)] = std::max(fit.consistent_high[std::size_t(i)], m.values[std::size_t(i)]);
    }
    kept.push_back(std::move(m));
    // Keep the best few only, so a wide region does not hold every draw in memory.
    if (kept.size() > 4 * kConsistentKept) {
      std::sort(kept.begin(), kept.end(),
                [](const MatchedDesign& a, const MatchedDesign& b) { return a.log_likelihood > b.log_likelihood; });
      kept.resize(kConsistentKept);
    }
  }
  std::sort(kept.begin(), kept.end(),
            [](const MatchedDesign& a, const MatchedDesign& b) { return a.log_likelihood > b.log_likelihood; });
  if (kept.size() > kConsistentKept) kept.resize(kConsistentKept);
  fit.consistent = !kept.empty();
  fit.chosen = fit.consistent ? kept.front() : least_implausible;
  fit.consistent_set = std::move(kept);
  return fit;
}

}  // namespace spudsim
