#include "experiments/diagnosis/effect_ranking.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "experiments/diagnosis/quasi_multinomial.h"
#include "experiments/diagnosis/stage_localisation.h"

namespace spudsim {
namespace {

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

bool observes(const std::vector<int>& stages, int s) {
  return s == kStart || std::find(stages.begin(), stages.end(), s) != stages.end();
}

const MagnitudeLevel& nearest_level(const EffectEnsemble& e, double m) {
  std::size_t best = 0;
  for (std::size_t l = 1; l < e.levels.size(); ++l)
    if (std::abs(e.levels[l].magnitude - m) < std::abs(e.levels[best].magnitude - m)) best = l;
  return e.levels[best];
}

// Residual gap of the bench after an effect at its estimated magnitude.
std::vector<ResidualSpan> residual_after(const std::vector<RunCounts>& bench, const EffectEnsemble& e,
                                         const MagnitudeEstimate& est, double alpha) {
  std::vector<ResidualSpan> out;
  const MagnitudeLevel& near = nearest_level(e, est.magnitude);
  for (std::size_t s = 0; s < est.spans_from.size(); ++s) {
    ResidualSpan r;
    r.from = est.spans_from[s];
    r.to = est.spans_to[s];
    r.name = span_name(r.from, r.to);
    const CountTable b = sum_span_tables(bench, r.from, r.to);
    const std::vector<double> p = predicted_span(e, r.from, r.to, est.magnitude);
    double g2 = 0.0;
    for (int row = 0; row < b.rows; ++row) {
      const double nr = b.row_total(row);
      if (!(nr > 0.0) || std::isnan(p[std::size_t(row * b.cols)])) continue;
      int cells = 0;
      for (int c = 0; c < b.cols; ++c) {
        if (!span_cell_possible(r.from, r.to, row, c)) continue;
        ++cells;
        const double n = b(row, c), q = p[std::size_t(row * b.cols + c)];
        if (n > 0.0 && q > 0.0) g2 += 2.0 * n * std::log(n / (nr * q));
      }
      r.df += std::max(0, cells - 1);
    }
    const double n_sim = sum_span_tables(near.runs, r.from, r.to).total(), n_bench = b.total();
    r.deviance = std::max(0.0, g2) * (n_sim > 0.0 ? n_sim / (n_sim + n_bench) : 1.0);
    out.push_back(r);
  }
  // One degree of freedom for the fitted magnitude, taken from the span with the most.
  if (!out.empty()) {
    auto most = std::max_element(out.begin(), out.end(),
                                 [](const ResidualSpan& a, const ResidualSpan& b) { return a.df < b.df; });
    if (most->df > 1) most->df -= 1;
  }
  std::vector<double> ps;
  for (ResidualSpan& r : out) {
    if (r.df > 0) {
      const QuasiTest t = quasi_test(r.deviance, r.df, est.dispersion, est.dispersion_df);
      r.statistic = t.statistic;
      r.p_value = t.p_value;
    }
    ps.push_back(r.p_value);
  }
  const std::vector<double> holm = holm_adjust(ps);
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i].p_holm = holm[i];
    out[i].significant = holm[i] < alpha;
  }
  return out;
}

// sum_rows w_row sum_c (pA - pB)^2 / pbar of one-stage span (from, to).
double span_distance(const EffectEnsemble& a, double ma, const EffectEnsemble& b, double mb, int from, int to) {
  const std::vector<double> pa = predicted_span(a, from, to, ma), pb = predicted_span(b, from, to, mb);
  std::vector<double> w(std::size_t(span_rows(from)), 1.0);
  if (from != kStart) {
    const std::vector<double> wa = predicted_span(a, kStart, from, ma), wb = predicted_span(b, kStart, from, mb);
    for (std::size_t i = 0; i < w.size(); ++i) w[i] = 0.5 * (wa[i] + wb[i]);
  }
  const int cols = span_cols(to);
  double d = 0.0;
  for (int row = 0; row < span_rows(from); ++row) {
    if (std::isnan(w[std::size_t(row)])) continue;
    for (int c = 0; c < cols; ++c) {
      const double x = pa[std::size_t(row * cols + c)], y = pb[std::size_t(row * cols + c)];
      if (std::isnan(x) || std::isnan(y)) continue;
      const double bar = 0.5 * (x + y);
      if (bar > 0.0) d += w[std::size_t(row)] * (x - y) * (x - y) / bar;
    }
  }
  return d;
}

// Outlet counts only, several or no stages possible: which could explain the residual, which are ruled out.
std::string residual_stages_text(const EffectRanking& r) {
  if (r.residual_summary.empty()) return "outlet counts only: stage counts would locate it";
  if (r.residual_stages_possible.empty()) return "from outlet counts, no single stage alone can explain what remains";
  std::string can, out;
  for (int k = 0; k < kStageCount; ++k) {
    const bool possible = std::find(r.residual_stages_possible.begin(), r.residual_stages_possible.end(), k) !=
                          r.residual_stages_possible.end();
    std::string& list = possible ? can : out;
    list += (list.empty() ? "" : " or ") + std::string(stage_name(k));
  }
  return "from outlet counts, stage " + can + " could alone explain what remains" +
         (out.empty() ? std::string() : ", " + out + " ruled out") + "; stage counts would tell which";
}

std::uint64_t mix(std::uint64_t x) {  // splitmix64
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace

// The measured limits that apply to a verdict (docs/diagnosis.md): from outlet counts, a named effect does not
// exclude an effect outside the library with the same outlet signature (collect_shift named as soil adhesion
// in 25/40 stand-in datasets), and the magnitude interval from few runs covers less than its level (0.910
// with 4 runs a side, 0.930-0.940 with 16 simulated runs a level).
namespace {

constexpr int kRunsForNominalCoverage = 16;

std::vector<std::string> caveats_of(const EffectRanking& r) {
  std::vector<std::string> out;
  if (!r.outlet_only || r.kind == VerdictKind::no_significant_gap) return out;
  if (r.kind == VerdictKind::named || r.kind == VerdictKind::ambiguous)
    out.push_back(
        "from outlet counts only, an unmodelled effect outside the library that changes the outlet counts as " +
        r.named + " does is not excluded; stage counts on the bench would test it");
  if (r.fewest_runs < kRunsForNominalCoverage)
    out.push_back("from outlet counts with " + std::to_string(r.fewest_runs) +
                  " runs in the smallest group, the magnitude intervals cover less than their level (about 0.91 "
                  "with 4 runs a side on the stand-in model, 0.93-0.94 with 16 simulated runs a level)");
  return out;
}

EffectRanking verdict_at(EffectRanking r, double threshold) {
  r.naming_threshold = threshold;
  r.named.clear();
  r.alternative.clear();
  if (!r.global.significant) {
    r.kind = VerdictKind::no_significant_gap;
    r.verdict = "no significant gap (" + r.global.summary + ")";
    return r;
  }
  const RankedEffect& best = r.ranking[std::size_t(r.best)];
  if (r.residual_significant) {
    r.kind = VerdictKind::unexplained;
    r.named = best.effect;
    r.verdict =
        r.residual_stage >= 0
            ? std::string("unexplained at stage ") + stage_name(r.residual_stage) + " (even " + best.effect +
                  " leaves a significant gap there" +
                  (r.residual_summary.empty() ? "" : "; from outlet counts, the only stage that can alone explain it") +
                  ")"
            : "unexplained (even " + best.effect + " leaves a significant gap; " + residual_stages_text(r) + ")";
    return r;
  }
  const RankedEffect& second = r.ranking[std::size_t(r.runner_up)];
  if (r.lead >= threshold) {
    r.kind = VerdictKind::named;
    r.named = best.effect;
    r.verdict = "named: " + best.effect + " (magnitude " + fmt("%.4g", best.estimate.magnitude) + ", interval " +
                fmt("%.4g", best.estimate.lower) + "-" + fmt("%.4g", best.estimate.upper) + ", QAIC lead " +
                fmt("%.1f", r.lead) + " over " + second.effect + ")";
    return r;
  }
  r.kind = VerdictKind::ambiguous;
  r.named = best.effect;
  r.alternative = second.effect;
  r.verdict = "ambiguous between " + best.effect + " and " + second.effect + " (QAIC lead " + fmt("%.1f", r.lead) +
              " < " + fmt("%.1f", threshold) + "); ";
  if (r.separating_to < 0)
    r.verdict += "no stage span separates them at this bench size: measure another condition";
  else
    r.verdict += "measure " + span_name(r.separating_from, r.separating_to) +
                 (r.separating_observed ? " again (more runs; already measured)" : "") + " (noncentrality " +
                 fmt("%.1f", r.separating_noncentrality) + ")";
  return r;
}

}  // namespace

EffectRanking with_naming_threshold(EffectRanking r, double threshold) {
  r = verdict_at(std::move(r), threshold);
  r.caveats = caveats_of(r);
  return r;
}

EffectRanking rank_effects(const std::vector<RunCounts>& bench, const std::vector<RunCounts>& base,
                           const std::vector<EffectEnsemble>& candidates, const EffectRankingOptions& o) {
  if (candidates.empty()) throw std::invalid_argument("rank_effects: no candidate effects");
  EffectRanking r;
  GlobalTestOptions go;
  go.alpha = o.alpha;
  go.assumed_dispersion = o.assumed_dispersion;
  r.global = global_test(bench, base, go);
  r.outlet_only = observed_stages(bench).size() == 1;
  r.fewest_runs = int(bench.size());
  for (const EffectEnsemble& e : candidates)
    for (const MagnitudeLevel& lv : e.levels) r.fewest_runs = std::min(r.fewest_runs, int(lv.runs.size()));

  MagnitudeFitOptions fo = o.fit;
  fo.assumed_dispersion = o.assumed_dispersion;
  std::vector<MagnitudeEstimate> fits;
  double pearson = 0.0;
  int df = 0;
  for (const EffectEnsemble& e : candidates) {
    fits.push_back(fit_magnitude(bench, e, fo));
    pearson += fits.back().dispersion * fits.back().dispersion_df;
    df += fits.back().dispersion_df;
  }
  r.dispersion = df > 0 ? pearson / df : o.assumed_dispersion;

  RankedEffect base_entry;
  base_entry.effect = kBaseModel;
  r.ranking.push_back(base_entry);
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    RankedEffect e;
    e.effect = candidates[i].effect;
    e.candidate = int(i);
    e.parameters = 1;
    e.estimate = fits[i];
    const double raw_lr = fits[i].likelihood_ratio * fits[i].dispersion;
    e.qaic_gain = raw_lr / r.dispersion - 2.0 * e.parameters;
    r.ranking.push_back(e);
  }
  std::stable_sort(r.ranking.begin(), r.ranking.end(),
                   [](const RankedEffect& a, const RankedEffect& b) { return a.qaic_gain > b.qaic_gain; });
  for (std::size_t i = 0; i < r.ranking.size(); ++i)
    if (r.ranking[i].candidate >= 0) {
      r.best = int(i);
      break;
    }
  r.runner_up = r.best == 0 ? 1 : 0;
  const RankedEffect& best = r.ranking[std::size_t(r.best)];
  const RankedEffect& second = r.ranking[std::size_t(r.runner_up)];
  r.lead = best.qaic_gain - second.qaic_gain;

  const EffectEnsemble& eb = candidates[std::size_t(best.candidate)];
  r.residual = residual_after(bench, eb, best.estimate, o.alpha);
  double p_min = 2.0;
  for (const ResidualSpan& s : r.residual)
    if (s.significant) {
      r.residual_significant = true;
      if (s.p_value < p_min) {
        p_min = s.p_value;
        r.residual_stage = s.from == kStart && s.to == kOutletStage && r.residual.size() == 1 ? -1 : s.to;
      }
    }
  if (r.residual_significant && r.residual_stage < 0) {  // outlet counts only: which stages could explain it
    const LocalisationResult where = localise_gap(bench, base, {o.alpha, o.assumed_dispersion});
    r.residual_summary = where.summary;
    for (const StageExplanation& e : where.stages)
      if (e.can_explain) r.residual_stages_possible.push_back(e.stage);
    if (r.residual_stages_possible.size() == 1) r.residual_stage = r.residual_stages_possible.front();
  }

  // The span that separates best and runner-up (the base model: the best effect's ensemble at 0).
  const EffectEnsemble& es = second.candidate >= 0 ? candidates[std::size_t(second.candidate)] : eb;
  const double ms = second.candidate >= 0 ? second.estimate.magnitude : 0.0;
  double n_bench = 0.0;
  for (const RunCounts& run : bench) n_bench += double(outlet_counts(run).total());
  const std::vector<int> seen = observed_stages(bench);
  int from = kStart;
  for (int to = 0; to < kStageCount; ++to) {
    const double lambda = n_bench * span_distance(eb, best.estimate.magnitude, es, ms, from, to) / r.dispersion;
    if (lambda > r.separating_noncentrality) {
      r.separating_noncentrality = lambda;
      r.separating_from = from;
      r.separating_to = to;
      r.separating_observed = observes(seen, from) && observes(seen, to);
    }
    from = to;
  }
  if (r.separating_noncentrality < o.separation_noncentrality) r.separating_to = -1;
  return with_naming_threshold(std::move(r), o.naming_threshold);
}

ThresholdCalibration calibrate_thresholds(const std::vector<LabelledRanking>& data, double target) {
  ThresholdCalibration c;
  c.target = target;
  if (data.empty()) throw std::invalid_argument("calibrate_thresholds: no datasets");
  std::vector<double> thresholds{0.0};
  for (const LabelledRanking& d : data) {
    (d.truth == kBaseModel ? c.base_datasets : c.effect_datasets) += 1;
    if (d.ranking.lead >= 0.0) thresholds.push_back(std::nextafter(d.ranking.lead, 1e300));
  }
  std::sort(thresholds.begin(), thresholds.end());
  thresholds.erase(std::unique(thresholds.begin(), thresholds.end()), thresholds.end());
  bool chosen = false;
  for (const double t : thresholds) {
    int base_named = 0, wrong = 0, missed = 0;
    for (const LabelledRanking& d : data) {
      const EffectRanking v = with_naming_threshold(d.ranking, t);
      const bool named = v.kind == VerdictKind::named;
      if (d.truth == kBaseModel) {
        base_named += named;
      } else {
        wrong += named && v.named != d.truth;
        missed += !(named && v.named == d.truth);
      }
    }
    const double rate = double(base_named + wrong) / double(data.size());
    c.curve.emplace_back(t, rate);
    if (!chosen && rate <= target) {
      chosen = true;
      c.threshold = t;
      c.false_naming_rate = rate;
      c.base_naming_rate = c.base_datasets ? double(base_named) / c.base_datasets : 0.0;
      c.wrong_naming_rate = c.effect_datasets ? double(wrong) / c.effect_datasets : 0.0;
      c.missed_effect_rate = c.effect_datasets ? double(missed) / c.effect_datasets : 0.0;
    }
  }
  return c;
}

EffectRanking rank_stand_in(const std::vector<StandInLibraryEffect>& library, const std::vector<EffectSetting>& truth,
                            int bench_runs, int sim_runs, int spoons, bool bench_stage_counts, std::uint64_t seed,
                            const EffectRankingOptions& options) {
  const StandInParams params;
  const std::uint64_t s = mix(seed);
  const std::vector<RunCounts> base = simulate_stand_in_runs(params, {}, sim_runs, spoons, mix(s + 1));
  std::vector<EffectEnsemble> candidates;
  for (std::size_t k = 0; k < library.size(); ++k) {
    EffectEnsemble e;
    e.effect = stand_in_effect_name(library[k].effect);
    for (std::size_t l = 0; l < library[k].magnitudes.size(); ++l) {
      const double m = library[k].magnitudes[l];
      e.levels.push_back({m, l == 0 && m == 0.0 ? base
                                                : simulate_stand_in_runs(params, {{library[k].effect, m}}, sim_runs,
                                                                         spoons, mix(s + 100 + 10 * k + l))});
    }
    candidates.push_back(std::move(e));
  }
  std::vector<RunCounts> bench = simulate_stand_in_runs(params, truth, bench_runs, spoons, mix(s + 2));
  if (!bench_stage_counts) bench = outlet_only(std::move(bench));
  return rank_effects(bench, base, candidates, options);
}

ThresholdCalibration calibrate_thresholds_stand_in(const StandInCalibrationDesign& d) {
  std::vector<LabelledRanking> data;
  for (int t = -1; t < int(d.truths.size()); ++t)
    for (int i = 0; i < d.datasets_per_truth; ++i) {
      LabelledRanking l;
      std::vector<EffectSetting> truth;
      if (t < 0) {
        l.truth = kBaseModel;
      } else {
        truth.push_back(d.truths[std::size_t(t)]);
        l.truth = stand_in_effect_name(d.truths[std::size_t(t)].effect);
      }
      l.ranking =
          rank_stand_in(d.library, truth, d.bench_runs, d.sim_runs, d.spoons, d.bench_stage_counts,
                        mix(d.seed * 1000003ULL + std::uint64_t(t + 1) * 100003ULL + std::uint64_t(i)), d.options);
      data.push_back(std::move(l));
    }
  return calibrate_thresholds(data, d.target);
}

}  // namespace spudsim
