#include "experiments/diagnosis/diagnosis_run.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "experiments/diagnosis/effect_library.h"
#include "experiments/diagnosis/simulated_run.h"
#include "io/scene.h"

namespace spudsim {
namespace fs = std::filesystem;

namespace {

std::string number(double v, int digits = 6) {
  if (!std::isfinite(v)) return "-";
  std::ostringstream s;
  s.precision(digits);
  s << v;
  return s.str();
}

std::string percent(double fraction) { return number(100.0 * fraction, 3); }

// A folder name from a condition name: letters, digits, '-', '_' and '.' kept, anything else '_'.
std::string folder_name(const std::string& s) {
  std::string out;
  for (char c : s) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.') ? c : '_';
  return out.empty() ? std::string("condition") : out;
}

std::vector<std::string> chosen_effects(const DiagnosisSpec& spec) {
  std::vector<std::string> names = spec.effects;
  if (names.empty())
    for (const LibraryEffect& e : effect_library()) names.push_back(e.name);
  for (const std::string& n : names) library_effect(n);  // throws for an unknown name
  for (const auto& [name, values] : spec.magnitudes)
    if (std::find(names.begin(), names.end(), name) == names.end())
      throw std::invalid_argument("magnitudes given for '" + name + "', which is not among the effects diagnosed");
  return names;
}

std::vector<double> magnitudes_of(const DiagnosisSpec& spec, const LibraryEffect& e) {
  const auto it = spec.magnitudes.find(e.name);
  std::vector<double> m = it == spec.magnitudes.end() ? e.default_magnitudes : it->second;
  if (m.empty()) throw std::invalid_argument(e.name + ": no magnitudes");
  for (std::size_t i = 0; i < m.size(); ++i)
    if (!(m[i] > 0.0) || (i > 0 && !(m[i] > m[i - 1])))
      throw std::invalid_argument(e.name + ": magnitudes must be > 0 and increasing (0, the base model, is added)");
  return m;
}

GapRow gap_row(const std::string& label, const std::vector<RunCounts>& bench_runs, const std::vector<RunCounts>& runs) {
  const OutletRates bench = outlet_rates(sum_outlet_counts(bench_runs));
  GapRow g;
  g.model = label;
  g.simulated = outlet_rates(sum_outlet_counts(runs));
  g.single_gap = bench.single - g.simulated.single;
  g.missing_gap = bench.missing - g.simulated.missing;
  g.multiple_gap = bench.multiple - g.simulated.multiple;
  return g;
}

// The level of `e` nearest magnitude m.
const MagnitudeLevel& nearest_level(const EffectEnsemble& e, double m) {
  const MagnitudeLevel* nearest = &e.levels.front();
  for (const MagnitudeLevel& l : e.levels)
    if (std::abs(l.magnitude - m) < std::abs(nearest->magnitude - m)) nearest = &l;
  return *nearest;
}

const RankedEffect* ranked(const EffectRanking& r, const std::string& effect) {
  for (const RankedEffect& e : r.ranking)
    if (e.effect == effect) return &e;
  return nullptr;
}

HeldOutCheck check_held_out(const std::string& name, const std::vector<ConditionDiagnosis>& conditions, double level) {
  HeldOutCheck h;
  h.held_out = name;
  const ConditionDiagnosis* held = nullptr;
  for (const ConditionDiagnosis& c : conditions) {
    if (c.name == name) {
      held = &c;
    } else if (c.analysed) {
      h.fitted_on.push_back(c.name);
    }
  }
  if (!held || !held->analysed) {
    h.error = "the held-out condition was not analysed" + (held ? ": " + held->error : std::string());
    return h;
  }
  if (h.fitted_on.empty()) {
    h.error = "no other condition was analysed to fit on";
    return h;
  }
  for (const EffectEnsemble& e : held->candidates) {
    std::vector<MagnitudeEstimate> estimates;
    for (const ConditionDiagnosis& c : conditions)
      if (c.name != name && c.analysed)
        if (const RankedEffect* r = ranked(c.ranking, e.effect)) estimates.push_back(r->estimate);
    if (!estimates.empty()) h.joint.push_back(joint_magnitude(estimates, level));
  }
  if (h.joint.empty()) {
    h.error = "no effect was fitted on the other conditions";
    return h;
  }
  std::sort(h.joint.begin(), h.joint.end(),
            [](const JointMagnitude& a, const JointMagnitude& b) { return a.qaic_gain > b.qaic_gain; });
  const JointMagnitude& best = h.joint.front();
  for (const EffectEnsemble& e : held->candidates)
    if (e.effect == best.effect) {
      const MagnitudeLevel& l = nearest_level(e, best.magnitude);
      h.before = gap_row(kBaseModel, held->bench, held->base);
      h.after = gap_row(best.effect + " at " + number(l.magnitude) + " (nearest simulated to the joint " +
                            number(best.magnitude, 3) + ")",
                        held->bench, l.runs);
    }
  const RankedEffect* own = ranked(held->ranking, best.effect);
  h.deviance_at_zero = profile_deviance(own->estimate, 0.0);
  h.deviance_at_joint = profile_deviance(own->estimate, best.magnitude);
  h.shrinks = h.deviance_at_joint < h.deviance_at_zero;
  h.done = true;
  return h;
}

}  // namespace

std::vector<DiagnosisJob> plan_diagnosis(const DiagnosisSpec& spec, const Measurements& measured) {
  if (spec.scene.empty() || spec.out_dir.empty())
    throw std::invalid_argument("diagnosis: a scene and an output folder are needed");
  if (spec.replicates < 2)
    throw std::invalid_argument(
        "diagnosis: replicates must be >= 2 (the run is the unit: one run gives no between-run dispersion)");
  if (measured.conditions.empty()) throw std::invalid_argument(measured.file + ": no conditions");
  if (!spec.hold_out.empty()) {
    const bool known = std::any_of(measured.conditions.begin(), measured.conditions.end(),
                                   [&](const ConditionData& c) { return c.name == spec.hold_out; });
    if (!known) throw std::invalid_argument(measured.file + ": no condition named '" + spec.hold_out + "' to hold out");
    if (measured.conditions.size() < 2)
      throw std::invalid_argument(measured.file + ": holding out '" + spec.hold_out +
                                  "' leaves no condition to fit on");
  }
  for (const std::string& o : spec.extra_overrides)
    if (o.rfind("simulation.seed=", 0) == 0)
      throw std::invalid_argument("--set simulation.seed: the diagnosis sets the seeds");
  const std::vector<std::string> effects = chosen_effects(spec);
  std::vector<DiagnosisJob> plan;
  std::vector<std::string> folders;
  for (std::size_t c = 0; c < measured.conditions.size(); ++c) {
    const ConditionData& cond = measured.conditions[c];
    const std::string folder = folder_name(cond.name);
    if (std::find(folders.begin(), folders.end(), folder) != folders.end())
      throw std::invalid_argument(measured.file + ": conditions '" + cond.name +
                                  "' and another share the folder name " + folder);
    folders.push_back(folder);
    std::vector<std::string> base_overrides = condition_overrides(cond);
    base_overrides.insert(base_overrides.end(), spec.extra_overrides.begin(), spec.extra_overrides.end());
    const Scene base_scene = load_scene(spec.scene, base_overrides);  // throws SceneError naming the key
    if (!base_scene.device)
      throw std::invalid_argument(spec.scene + ": no device: section; a diagnosis needs a metering device");
    if (!spec.restart.empty()) check_restart(spec.restart, base_scene, cond.name + " base", spec.replicates);
    struct Setting {
      std::string effect;
      double magnitude;
      std::vector<std::string> overrides;
    };
    std::vector<Setting> settings = {{"", 0.0, {}}};
    for (const std::string& name : effects) {
      const LibraryEffect& e = library_effect(name);
      for (const double m : magnitudes_of(spec, e)) {
        Setting s{name, m, e.overrides(m, base_scene)};
        std::vector<std::string> all = base_overrides;
        all.insert(all.end(), s.overrides.begin(), s.overrides.end());
        const Scene with = load_scene(spec.scene, all);
        if (!spec.restart.empty()) {
          try {
            check_restart(spec.restart, with, cond.name + " " + name + "=" + number(m), spec.replicates);
          } catch (const std::invalid_argument& e) {
            throw std::invalid_argument(std::string(e.what()) + " (" + name +
                                        " cannot continue from a checkpoint: leave it out with --effects)");
          }
        }
        if (name == "soil_adhesion" && !soil_adhesion_reaches_the_potatoes(with, m))
          throw std::invalid_argument(spec.scene +
                                      ": soil_adhesion sets interactions[0].cohesion_energy_density, but "
                                      "interactions[0] is not the potato-potato pair; list that pair first");
        settings.push_back(std::move(s));
      }
    }
    for (std::size_t k = 0; k < settings.size(); ++k) {
      const Setting& s = settings[k];
      const std::string sub = s.effect.empty() ? std::string("base") : s.effect + "=" + number(s.magnitude);
      for (int r = 0; r < spec.replicates; ++r) {
        DiagnosisJob j;
        j.condition = c;
        j.effect = s.effect;
        j.magnitude = s.magnitude;
        j.job.index = plan.size();
        j.job.value = cond.name + " " + (s.effect.empty() ? std::string("base") : sub);
        j.job.replicate = r;
        // Independent seeds for every setting: the magnitude fit takes the levels as independent samples,
        // and with seeds shared between levels (common random numbers) their errors would be one offset
        // that no pooling reduces, so the intervals would be too narrow (measured: 8 of 12 covered).
        j.job.seed = spec.first_seed + std::uint64_t(k) * std::uint64_t(spec.replicates) + std::uint64_t(r);
        j.job.overrides = base_overrides;
        j.job.overrides.insert(j.job.overrides.end(), s.overrides.begin(), s.overrides.end());
        j.job.overrides.push_back("simulation.seed=" + std::to_string(j.job.seed));
        j.job.out_dir = (fs::path(spec.out_dir) / folder / sub / ("seed" + std::to_string(j.job.seed))).string();
        j.job.log_path = j.job.out_dir + "/log.txt";
        j.job.restart = spec.restart;
        plan.push_back(std::move(j));
      }
    }
  }
  return plan;
}

Diagnosis analyse_diagnosis(const DiagnosisSpec& spec, const Measurements& measured,
                            const std::vector<DiagnosisJob>& plan, const std::vector<JobResult>& results) {
  if (plan.size() != results.size()) throw std::invalid_argument("analyse_diagnosis: one result per job expected");
  Diagnosis d;
  d.runs = plan.size();
  const std::vector<std::string> effects = chosen_effects(spec);
  for (std::size_t c = 0; c < measured.conditions.size(); ++c) {
    ConditionDiagnosis cd;
    cd.name = measured.conditions[c].name;
    cd.bench = measured.conditions[c].runs;
    std::map<std::string, std::map<double, std::vector<RunCounts>>> by_effect;
    for (std::size_t i = 0; i < plan.size(); ++i) {
      const DiagnosisJob& j = plan[i];
      if (j.condition != c) continue;
      std::string problem;
      if (results[i].status != JobStatus::kOk) {
        problem = j.job.value + " seed " + std::to_string(j.job.seed) + ": " + to_string(results[i].status) + " (log " +
                  j.job.log_path + ")";
      } else {
        try {
          SimulatedRun run = read_simulated_run(j.job.out_dir + "/results.h5");
          cd.capped_counts += run.capped;
          if (j.effect.empty())
            cd.base.push_back(std::move(run.run));
          else
            by_effect[j.effect][j.magnitude].push_back(std::move(run.run));
        } catch (const std::exception& e) {
          problem = e.what();
        }
      }
      if (!problem.empty()) {
        ++cd.failed_runs;
        ++d.failed;
        cd.problems.push_back(problem);
      }
    }
    for (const std::string& name : effects) {
      EffectEnsemble ensemble;
      ensemble.effect = name;
      ensemble.levels.push_back({0.0, cd.base});
      for (const auto& [m, runs] : by_effect[name])
        if (runs.size() >= 2) ensemble.levels.push_back({m, runs});
      if (ensemble.levels.size() >= 2) cd.candidates.push_back(std::move(ensemble));
    }
    if (cd.base.size() < 2) {
      cd.error = "fewer than 2 base-model runs finished";
    } else if (cd.candidates.empty()) {
      cd.error = "no effect has 2 finished runs at a magnitude";
    } else {
      try {
        cd.localisation = localise_gap(cd.bench, cd.base, {spec.ranking.alpha, spec.ranking.assumed_dispersion});
        cd.ranking = rank_effects(cd.bench, cd.base, cd.candidates, spec.ranking);
        cd.gaps.push_back(gap_row(kBaseModel, cd.bench, cd.base));
        cd.secondary_base = compare_secondary_measures(cd.bench, cd.base, spec.ranking.alpha);
        if (cd.ranking.best >= 0) {
          const RankedEffect& best = cd.ranking.ranking[std::size_t(cd.ranking.best)];
          const MagnitudeLevel& nearest =
              nearest_level(cd.candidates[std::size_t(best.candidate)], best.estimate.magnitude);
          cd.gaps.push_back(gap_row(best.effect + " at " + number(nearest.magnitude) + " (nearest simulated to " +
                                        number(best.estimate.magnitude, 3) + ")",
                                    cd.bench, nearest.runs));
          if (!cd.secondary_base.empty())
            cd.secondary_best = compare_secondary_measures(cd.bench, nearest.runs, spec.ranking.alpha);
        }
        cd.analysed = true;
      } catch (const std::exception& e) {
        cd.error = e.what();
      }
    }
    d.conditions.push_back(std::move(cd));
  }
  if (!spec.hold_out.empty()) d.held_out = check_held_out(spec.hold_out, d.conditions, spec.ranking.fit.level);
  return d;
}

Diagnosis run_diagnosis(const DiagnosisSpec& spec, const Measurements& measured, const SweepRunOptions& options) {
  const std::vector<DiagnosisJob> plan = plan_diagnosis(spec, measured);
  std::vector<SweepJob> jobs;
  for (const DiagnosisJob& j : plan) jobs.push_back(j.job);
  const std::vector<JobResult> results = run_jobs(spec.scene, jobs, spec.jobs, options);
  Diagnosis d = analyse_diagnosis(spec, measured, plan, results);
  d.stopped = std::any_of(results.begin(), results.end(), [](const JobResult& r) {
    return r.status == JobStatus::kInterrupted || r.status == JobStatus::kNotRun;
  });
  return d;
}

namespace {

using Json = nlohmann::ordered_json;  // keys in the order written, for people reading diagnosis.json

// The report's opening: the bench, the simulation and the runs.
void write_report_header(std::ostream& m, Json& j, const DiagnosisSpec& spec, const Measurements& measured,
                         const Diagnosis& d) {
  j["measured"] = measured.file;
  j["scene"] = spec.scene;
  j["replicates"] = spec.replicates;
  j["first_seed"] = spec.first_seed;
  j["extra_overrides"] = spec.extra_overrides;
  j["runs"] = d.runs;
  j["failed"] = d.failed;
  j["stopped"] = d.stopped;
  m << "# Gap diagnosis\n\nBench: `" << measured.file << "`; simulation: `" << spec.scene << "`, " << spec.replicates
    << " seeds per model (from " << spec.first_seed << ")";
  if (!spec.extra_overrides.empty()) {
    m << ", with";
    for (const std::string& o : spec.extra_overrides) m << " `" << o << "`";
  }
  m << "; " << d.runs << " runs, " << d.failed << " failed. Method: docs/diagnosis.md. Figures: "
    << "`profiles_K.png`, each effect's profile deviance per analysed condition K (`spudsim diagnose` draws them).\n";
  if (d.stopped) m << "\n**Stopped before every run finished: the numbers below use the runs that did.**\n";
}

// What the best effect leaves, span by span (Holm over the spans); the spans as JSON.
Json write_residual(std::ostream& m, const EffectRanking& r) {
  Json residual_spans = Json::array();
  if (r.best >= 0 && !r.residual.empty()) {
    m << "- What " << r.ranking[std::size_t(r.best)].effect << " leaves (Holm over the spans):";
    for (const ResidualSpan& s : r.residual) {
      m << " " << s.name << " F = " << number(s.statistic, 3) << " on " << s.df
        << " df, Holm p = " << number(s.p_holm, 3) << (s.significant ? " (significant)" : "") << ";";
      residual_spans.push_back({{"span", s.name},
                                {"statistic", s.statistic},
                                {"df", s.df},
                                {"p", s.p_value},
                                {"p_holm", s.p_holm},
                                {"significant", s.significant}});
    }
    m << "\n";
    if (!r.residual_summary.empty()) m << "  - From outlet counts, " << r.residual_summary << ".\n";
  }
  return residual_spans;
}

// The ranking table: every model's QAIC gain and magnitude interval; the models as JSON.
Json write_ranking(std::ostream& m, const EffectRanking& r, double level) {
  m << "\n| model | QAIC gain | magnitude [" << number(100 * level, 3) << " % interval] | note |\n|---|---|---|---|\n";
  Json ranking = Json::array();
  for (const RankedEffect& e : r.ranking) {
    m << "| " << e.effect << " | " << number(e.qaic_gain, 3) << " | ";
    Json je = {{"effect", e.effect}, {"qaic_gain", e.qaic_gain}};
    if (e.candidate >= 0) {
      m << number(e.estimate.magnitude, 3) << " [" << (e.estimate.lower_bounded ? number(e.estimate.lower, 3) : "0")
        << ", " << (e.estimate.upper_bounded ? number(e.estimate.upper, 3) : ">" + number(e.estimate.upper, 3)) << "]";
      je["magnitude"] = e.estimate.magnitude;
      je["interval"] = {e.estimate.lower, e.estimate.upper};
      je["lower_bounded"] = e.estimate.lower_bounded;
      je["upper_bounded"] = e.estimate.upper_bounded;
      je["likelihood_ratio"] = e.estimate.likelihood_ratio;
      je["dispersion"] = e.estimate.dispersion;
      je["interval_dispersion"] = e.estimate.interval_dispersion;
      je["interval_dispersion_df"] = e.estimate.interval_dispersion_df;
      je["critical"] = e.estimate.critical;  // on profile x dispersion / interval_dispersion
      Json profile = Json::array();
      for (const auto& [mag, dev] : e.estimate.profile) profile.push_back({mag, dev});
      je["profile"] = profile;  // (m, 2 (l(m_hat) - l(m))) on the fit's grid, phi's scale
    } else {
      m << "-";
    }
    m << " | " << e.estimate.note << " |\n";
    ranking.push_back(je);
  }
  return ranking;
}

// How far the gap shrinks, model by model; the rows as JSON.
Json write_gaps(std::ostream& m, const ConditionDiagnosis& c) {
  m << "\nHow far the gap shrinks (bench minus simulation, percentage points):\n\n"
    << "| simulation | D | M1 | multiple | gap in D | gap in M1 | gap in multiple |\n|---|---|---|---|---|---|---|\n";
  Json gaps = Json::array();
  for (const GapRow& g : c.gaps) {
    m << "| " << g.model << " | " << percent(g.simulated.single) << " | " << percent(g.simulated.missing) << " | "
      << percent(g.simulated.multiple) << " | " << percent(g.single_gap) << " | " << percent(g.missing_gap) << " | "
      << percent(g.multiple_gap) << " |\n";
    gaps.push_back({{"model", g.model},
                    {"single", g.simulated.single},
                    {"missing", g.simulated.missing},
                    {"multiple", g.simulated.multiple},
                    {"single_gap", g.single_gap},
                    {"missing_gap", g.missing_gap},
                    {"multiple_gap", g.multiple_gap}});
  }
  return gaps;
}

// The other measurements (run means) against the base model and the best effect; the rows as JSON.
Json write_secondary(std::ostream& m, const ConditionDiagnosis& c) {
  Json secondary = Json::array();
  if (!c.secondary_base.empty()) {
    const std::string best_model = c.gaps.size() > 1 ? c.gaps[1].model : "";
    m << "\nOther measurements (run means, the run the unit; not used in the verdict; Holm over the quantities):\n\n"
      << "| quantity | bench (runs) | base model mean (SD, runs) | test | Holm p |"
      << (best_model.empty() ? "" : " " + best_model + " mean | Holm p |") << "\n|---|---|---|---|---|"
      << (best_model.empty() ? "" : "---|---|") << "\n";
    for (std::size_t q = 0; q < c.secondary_base.size(); ++q) {
      const MeasureComparison& a = c.secondary_base[q];
      m << "| " << a.quantity << " | " << number(a.bench_mean, 4) << " (" << a.bench_runs << ") | "
        << number(a.simulated_mean, 4) << " (" << number(a.simulated_sd, 3) << ", " << a.simulated_runs << ") | "
        << (a.tested ? a.method + ": t = " + number(a.statistic, 3) + " on " + number(a.df, 3) + " df" : a.method)
        << " | " << (a.tested ? number(a.p_holm, 3) + (a.significant ? " (significant)" : "") : "-") << " |";
      Json jq = {{"quantity", a.quantity},
                 {"bench_mean", a.bench_mean},
                 {"bench_runs", a.bench_runs},
                 {"base_mean", a.simulated_mean},
                 {"base_sd", a.simulated_sd},
                 {"base_runs", a.simulated_runs},
                 {"tested", a.tested},
                 {"method", a.method},
                 {"statistic", a.statistic},
                 {"df", a.df},
                 {"p", a.p_value},
                 {"p_holm", a.p_holm},
                 {"significant", a.significant}};
      if (!best_model.empty()) {
        const MeasureComparison* e = nullptr;
        for (const MeasureComparison& x : c.secondary_best)
          if (x.quantity == a.quantity) e = &x;
        if (e != nullptr) {
          m << " " << number(e->simulated_mean, 4) << " | " << (e->tested ? number(e->p_holm, 3) : "-") << " |";
          jq["best_effect"] = {{"model", best_model}, {"mean", e->simulated_mean}, {"sd", e->simulated_sd},
                               {"tested", e->tested}, {"p_holm", e->p_holm},       {"significant", e->significant}};
        } else {
          m << " - | - |";
        }
      }
      m << "\n";
      secondary.push_back(jq);
    }
  }
  return secondary;
}

// One condition's section: the verdict, where the gap is, the ranking, the gaps and the secondary measures.
Json write_condition(std::ostream& m, const ConditionDiagnosis& c, const DiagnosisSpec& spec) {
  Json jc;
  jc["name"] = c.name;
  jc["failed_runs"] = c.failed_runs;
  jc["capped_counts"] = c.capped_counts;
  jc["problems"] = c.problems;
  m << "\n## Condition " << c.name << "\n\n";
  for (const std::string& p : c.problems) m << "- failed: " << p << "\n";
  if (!c.analysed) {
    m << "Not analysed: " << c.error << ".\n";
    jc["analysed"] = false;
    jc["error"] = c.error;
    return jc;
  }
  const EffectRanking& r = c.ranking;
  m << "**Verdict: " << r.verdict << "**\n\n";
  for (const std::string& caveat : r.caveats) m << "- Caveat: " << caveat << ".\n";
  m << "- Is there a gap? " << r.global.summary << "\n";
  m << "- Where? " << c.localisation.summary << "\n";
  const Json residual_spans = write_residual(m, r);
  std::vector<std::string> possible;
  for (const int k : r.residual_stages_possible) possible.push_back(stage_name(k));
  if (c.capped_counts > 0)
    m << "- " << c.capped_counts << " simulated stage counts were capped at the previous stage's (a seed "
      << "gained after collecting, simulated_run.h).\n";
  const Json ranking = write_ranking(m, r, spec.ranking.fit.level);
  const Json gaps = write_gaps(m, c);
  const Json secondary = write_secondary(m, c);
  const OutletRates bench = outlet_rates(sum_outlet_counts(c.bench));
  m << "\nBench: D " << percent(bench.single) << " %, M1 " << percent(bench.missing) << " %, multiple "
    << percent(bench.multiple) << " % over " << c.bench.size() << " runs.\n";
  jc["analysed"] = true;
  jc["verdict"] = r.verdict;
  jc["caveats"] = r.caveats;
  jc["verdict_kind"] = int(r.kind);
  jc["named"] = r.named;
  jc["alternative"] = r.alternative;
  jc["global"] = {{"outlet_statistic", r.global.statistic},
                  {"outlet_df", r.global.df},
                  {"p", r.global.p_value},
                  {"dispersion", r.global.dispersion},
                  {"rao_scott_spread", r.global.spread},
                  {"significant", r.global.significant},
                  {"outlet_p", r.global.outlet_p_value},
                  {"stage_counts", r.global.stage_counts},
                  {"combined_statistic", r.global.combined_statistic},
                  {"combined_df", r.global.combined_df},
                  {"detectable_missing_gap", r.global.detectable_missing_gap},
                  {"detectable_multiple_gap", r.global.detectable_multiple_gap},
                  {"summary", r.global.summary}};
  jc["localisation"] = {{"summary", c.localisation.summary}, {"located", c.localisation.located}};
  jc["residual"] = {{"significant", r.residual_significant},
                    {"stage", r.residual_stage >= 0 ? Json(stage_name(r.residual_stage)) : nullptr},
                    {"spans", residual_spans},
                    {"stages_possible", possible},
                    {"summary", r.residual_summary}};
  jc["ranking"] = ranking;
  jc["gaps"] = gaps;
  jc["secondary_measures"] = secondary;
  jc["bench"] = {
      {"single", bench.single}, {"missing", bench.missing}, {"multiple", bench.multiple}, {"runs", c.bench.size()}};
  return jc;
}

// The held-out check: the joint fit and what it does on the condition that took no part in it.
Json write_held_out(std::ostream& m, const HeldOutCheck& h) {
  m << "\n## Held-out condition " << h.held_out << "\n\n";
  Json jh = {{"held_out", h.held_out}, {"done", h.done}};
  if (!h.done) {
    m << "Not checked: " << h.error << ".\n";
    jh["error"] = h.error;
  } else {
    m << "Magnitudes fitted jointly on";
    for (const std::string& c : h.fitted_on) m << " " << c;
    m << " (one magnitude for all; joint_fit.h):\n\n| effect | joint QAIC gain | magnitude [interval] "
         "|\n|---|---|---|\n";
    Json joint = Json::array();
    for (const JointMagnitude& e : h.joint) {
      m << "| " << e.effect << " | " << number(e.qaic_gain, 3) << " | " << number(e.magnitude, 3) << " ["
        << number(e.lower, 3) << ", " << number(e.upper, 3) << "] |\n";
      joint.push_back({{"effect", e.effect},
                       {"qaic_gain", e.qaic_gain},
                       {"magnitude", e.magnitude},
                       {"interval", {e.lower, e.upper}},
                       {"lower_bounded", e.lower_bounded},
                       {"upper_bounded", e.upper_bounded}});
    }
    m << "\nOn " << h.held_out << ", which took no part in that fit (bench minus simulation, percentage points):\n\n"
      << "| simulation | gap in D | gap in M1 | gap in multiple |\n|---|---|---|---|\n";
    for (const GapRow* g : {&h.before, &h.after})
      m << "| " << g->model << " | " << percent(g->single_gap) << " | " << percent(g->missing_gap) << " | "
        << percent(g->multiple_gap) << " |\n";
    m << "\nIts own profile deviance: " << number(h.deviance_at_zero, 4) << " without the effect, "
      << number(h.deviance_at_joint, 4) << " at the joint magnitude: the effect "
      << (h.shrinks ? "explains part of the held-out gap" : "does not improve the held-out fit") << ".\n";
    jh["fitted_on"] = h.fitted_on;
    jh["joint"] = joint;
    jh["before"] = {{"single_gap", h.before.single_gap},
                    {"missing_gap", h.before.missing_gap},
                    {"multiple_gap", h.before.multiple_gap}};
    jh["after"] = {{"model", h.after.model},
                   {"single_gap", h.after.single_gap},
                   {"missing_gap", h.after.missing_gap},
                   {"multiple_gap", h.after.multiple_gap}};
    jh["deviance_at_zero"] = h.deviance_at_zero;
    jh["deviance_at_joint"] = h.deviance_at_joint;
    jh["shrinks"] = h.shrinks;
  }
  return jh;
}

}  // namespace

std::vector<std::string> write_diagnosis_report(const DiagnosisSpec& spec, const Measurements& measured,
                                                const Diagnosis& d) {
  fs::create_directories(spec.out_dir);
  const std::string md_path = (fs::path(spec.out_dir) / "diagnosis.md").string();
  const std::string json_path = (fs::path(spec.out_dir) / "diagnosis.json").string();
  std::ostringstream m;
  Json j;
  write_report_header(m, j, spec, measured, d);
  Json conditions = Json::array();
  for (const ConditionDiagnosis& c : d.conditions) conditions.push_back(write_condition(m, c, spec));
  j["conditions"] = conditions;
  if (!spec.hold_out.empty()) j["held_out"] = write_held_out(m, d.held_out);
  for (const auto& [path, text] :
       {std::pair<std::string, std::string>{md_path, m.str()}, {json_path, j.dump(2) + "\n"}}) {
    std::ofstream out(path);
    out << text;
    if (!out) throw std::runtime_error(path + ": cannot write");
  }
  return {md_path, json_path};
}

}  // namespace spudsim
