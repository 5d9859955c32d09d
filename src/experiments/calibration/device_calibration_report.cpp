#include "experiments/calibration/device_calibration_report.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "experiments/calibration/device_targets.h"
#include "experiments/calibration/report_files.h"

namespace spudsim {

namespace {

using Json = nlohmann::ordered_json;

std::string output_name(const DeviceCampaign& c, const CampaignOutput& o) {
  return c.levels[o.level].name + " " + o.target;
}

Json prediction_json(const DeviceCampaign& c, const OutputPrediction& p) {
  return Json{{"level", c.levels[p.output.level].name},
              {"target", p.output.target},
              {"paper", p.output.paper},
              {"mean", p.mean},
              {"emulator_sd", p.emulator_sd},
              {"series_sd", p.series_sd},
              {"lower", p.lower},
              {"upper", p.upper},
              {"implausibility", p.implausibility}};
}

void prediction_table(std::ostream& m, const DeviceCampaign& c, const std::vector<OutputPrediction>& predictions) {
  m << "| level | target | paper | emulated | 95 % interval for one series | implausibility "
       "|\n|---|---|---|---|---|---|\n";
  for (const OutputPrediction& p : predictions)
    m << "| " << c.levels[p.output.level].name << " | " << p.output.target << " | " << report_number(p.output.paper)
      << " | " << report_number(p.mean) << " (emulator sd " << report_number(p.emulator_sd, 2) << ") | ["
      << report_number(p.lower, 3) << ", " << report_number(p.upper, 3) << "] | " << report_number(p.implausibility, 3)
      << " |\n";
}

}  // namespace

std::vector<std::string> write_screening_report(const DeviceCampaign& c, const ElementaryEffects& e,
                                                const std::vector<int>& kept, const std::string& out_dir) {
  const ReportFiles files = report_files(out_dir, "screening");
  std::ostringstream m;
  Json j;
  j["campaign"] = c.file;
  j["trajectories"] = c.design.screening_trajectories;
  m << "# Device calibration: screening (Morris elementary effects)\n\nCampaign `" << c.file << "`, "
    << c.design.screening_trajectories << " trajectories on a grid of " << c.design.screening_grid
    << " levels. Each cell: mu* (sigma), the mean |change| of the target over the parameter's whole range, "
       "and the spread of the changes (a large sigma: interactions or curvature). Score: the largest mu* over "
       "the targets, each divided by its target's sd over the screening runs.\n\n| parameter |";
  for (const CampaignOutput& o : e.outputs) m << " " << output_name(c, o) << " |";
  m << " feasibility | score | kept |\n|---|";
  for (std::size_t k = 0; k < e.outputs.size(); ++k) m << "---|";
  m << "---|---|---|\n";
  Json params = Json::array();
  for (std::size_t i = 0; i < c.parameters.size(); ++i) {
    const bool is_kept = std::find(kept.begin(), kept.end(), int(i)) != kept.end();
    m << "| " << parameter_leaf(c.parameters[i].key) << " |";
    Json p{{"key", c.parameters[i].key}, {"score", e.score[i]}, {"kept", is_kept}};
    Json effects = Json::array();
    for (std::size_t k = 0; k < e.outputs.size(); ++k) {
      if (e.count[k][i] == 0)
        m << " - |";  // no step of this parameter had runs at both ends
      else
        m << " " << report_number(e.mu_star[k][i], 3) << " (" << report_number(e.sigma[k][i], 2) << ") |";
      effects.push_back({{"output", output_name(c, e.outputs[k])},
                         {"mu_star", e.mu_star[k][i]},
                         {"sigma", e.sigma[k][i]},
                         {"effects", e.count[k][i]}});
    }
    p["effects"] = effects;
    p["feasibility"] = e.feasibility[i];
    params.push_back(p);
    m << " " << report_number(e.feasibility[i], 2) << " | " << report_number(e.score[i], 3) << " | "
      << (is_kept ? "yes" : "") << " |\n";
  }
  j["parameters"] = params;
  j["infeasible"] = e.infeasible;
  m << "\nFeasibility: mu* of the design's feasibility (1 or 0): how often a step of the parameter over its "
       "range makes or breaks a design. Infeasible screening designs ("
    << e.infeasible.size() << " of " << c.design.screening_trajectories * int(c.parameters.size() + 1) << "):\n\n";
  for (const std::string& why : e.infeasible) m << "- " << why << "\n";
  write_report_text(files.md, m.str());
  write_report_text(files.json, j.dump(2) + "\n");
  return {files.md, files.json};
}

std::vector<std::string> write_calibration_report(const DeviceCampaign& c, const DeviceFit& fit,
                                                  const std::string& out_dir) {
  const ReportFiles files = report_files(out_dir, "calibration");
  std::ostringstream m;
  Json j;
  j["campaign"] = c.file;
  j["scene"] = c.scene;
  j["feasible_designs"] = fit.feasible_points;
  j["infeasible"] = fit.infeasible;
  m << "# Device calibration against the paper\n\nCampaign `" << c.file << "`, scene `" << c.scene
    << "`: " << fit.feasible_points << " feasible designs, " << fit.infeasible.size() << " infeasible.\n\n";
  if (!fit.infeasible.empty()) {
    m << "Infeasible designs (pinches, strays or impacts past " << report_number(c.max_impact_j) << " J):\n\n";
    for (const std::string& s : fit.infeasible) m << "- " << s << "\n";
    m << "\n";
  }
  m << "## History matching\n\n";
  if (fit.feasibility_emulated)
    m << "Feasibility is emulated over every design run (1 or 0; leave-one-out residuals within 2 sd: "
      << report_number(fit.feasibility_loo_within_2, 2) << "): " << fit.feasible_draws << " of " << fit.samples
      << " space-filling draws are feasible (emulated feasibility at least 0.5). ";
  else
    m << "Every design run was feasible. ";
  m << fit.not_ruled_out << " of the " << fit.feasible_draws << " feasible draws have every implausibility within "
    << report_number(c.matching.cutoff) << ". ";
  m << (fit.consistent ? "The chosen geometry is the one of highest likelihood of the paper's counts among them."
                       : "**No design is consistent with the paper**: the chosen geometry below is the least "
                         "implausible draw, shown to say how far the device stays from the paper.")
    << "\n\n| parameter | chosen | consistent range | range allowed | base |\n|---|---|---|---|---|\n";
  Json chosen = Json::array();
  for (std::size_t i = 0; i < c.parameters.size(); ++i) {
    const CampaignParameter& p = c.parameters[i];
    m << "| " << p.key << " | " << report_number(fit.chosen.values[i]) << " | ";
    if (fit.consistent)
      m << report_number(fit.consistent_low[i]) << " - " << report_number(fit.consistent_high[i]);
    else
      m << "-";
    m << " | " << report_number(p.low) << " - " << report_number(p.high) << " | " << report_number(p.base) << " |\n";
    chosen.push_back({{"key", p.key},
                      {"value", fit.chosen.values[i]},
                      {"consistent_low", fit.consistent ? Json(fit.consistent_low[i]) : Json()},
                      {"consistent_high", fit.consistent ? Json(fit.consistent_high[i]) : Json()}});
  }
  j["consistent"] = fit.consistent;
  j["draws"] = fit.samples;
  j["feasibility_emulated"] = fit.feasibility_emulated;
  j["feasibility_loo_within_2"] = fit.feasibility_loo_within_2;
  j["feasible_draws"] = fit.feasible_draws;
  j["chosen_feasibility"] = fit.chosen.feasibility;
  j["not_ruled_out"] = fit.not_ruled_out;
  j["chosen"] = chosen;
  j["chosen_log_likelihood"] = fit.chosen.log_likelihood;
  j["chosen_max_implausibility"] = fit.chosen.max_implausibility;
  m << "\nLog-likelihood of the paper's counts " << report_number(fit.chosen.log_likelihood)
    << ", largest implausibility " << report_number(fit.chosen.max_implausibility, 3) << ", emulated feasibility "
    << report_number(fit.chosen.feasibility, 2) << ".\n\n## Fit table\n\n";
  prediction_table(m, c, fit.chosen.predictions);
  Json predictions = Json::array();
  for (const OutputPrediction& p : fit.chosen.predictions) predictions.push_back(prediction_json(c, p));
  j["fit"] = predictions;

  m << "\n## Sensitivities\n\nMain-effect index of each parameter on each target (the share of the target's "
       "variance over the ranges that the parameter alone explains), from the emulators. Emulator check: the "
       "share of leave-one-out residuals within +-2 sd (about 0.95 for a sound emulator).\n\n| target | designs | LOO "
       "within 2 sd |";
  for (const CampaignParameter& p : c.parameters) m << " " << parameter_leaf(p.key) << " |";
  m << "\n|---|---|---|";
  for (std::size_t i = 0; i < c.parameters.size(); ++i) m << "---|";
  m << "\n";
  Json emulators = Json::array();
  for (const OutputEmulator& em : fit.emulators) {
    m << "| " << output_name(c, em.output) << " | " << em.points << " | " << report_number(em.loo_within_2, 2) << " |";
    for (double s : em.sensitivity) m << " " << report_number(s, 2) << " |";
    m << "\n";
    emulators.push_back({{"output", output_name(c, em.output)},
                         {"designs", em.points},
                         {"loo_within_2", em.loo_within_2},
                         {"length_scales", em.gp.length_scales()},
                         {"sensitivity", em.sensitivity}});
  }
  j["emulators"] = emulators;
  Json set = Json::array();
  for (const MatchedDesign& d : fit.consistent_set)
    set.push_back(
        {{"values", d.values}, {"log_likelihood", d.log_likelihood}, {"max_implausibility", d.max_implausibility}});
  j["consistent_set"] = set;
  write_report_text(files.md, m.str());
  write_report_text(files.json, j.dump(2) + "\n");
  return {files.md, files.json};
}

std::vector<std::string> write_prediction_report(const DeviceCampaign& c, const DeviceFit& fit,
                                                 const PointResponse& chosen, const std::string& out_dir) {
  const ReportFiles files = report_files(out_dir, "prediction");
  std::ostringstream m;
  Json j;
  j["point"] = chosen.point.name;
  j["values"] = chosen.point.values;
  j["feasible"] = chosen.feasible;
  m << "# Device calibration: the chosen geometry run (" << chosen.point.name << ")\n\n"
    << (chosen.feasible ? "" : "**Infeasible in these runs: " + chosen.infeasible + "**\n\n")
    << "Held-out levels were not fitted: they are the prediction. The interval is that of one of the paper's "
       "series under the runs' mean (its sampling noise and the runs' spread; device_targets.h), and 'inside' "
       "says whether the paper's count lies in it.\n\n"
       "| level | held out | runs | target | paper | runs' mean | 95 % interval of a series | inside | emulated |\n"
       "|---|---|---|---|---|---|---|---|---|\n";
  Json rows = Json::array();
  for (std::size_t l = 0; l < c.levels.size(); ++l) {
    const LevelResponse& lr = chosen.levels[l];
    for (const auto& [name, paper] : c.levels[l].targets) {
      const auto it = lr.mean.find(name);
      const double ran = it == lr.mean.end() ? std::nan("") : it->second;
      double emulated = std::nan("");
      for (const OutputPrediction& p : fit.chosen.predictions)
        if (p.output.level == l && p.output.target == name) emulated = p.mean;
      const TargetDefinition& t = *find_target(name);
      const bool measured = !std::isnan(ran);
      const SeriesInterval interval =
          measured ? series_interval(t, ran, lr.spoon_sd, c.levels[l].spoons, lr.mean_var.at(name)) : SeriesInterval{};
      m << "| " << c.levels[l].name << " | " << (c.levels[l].held_out ? "yes" : "") << " | " << lr.runs << " | " << name
        << " | " << report_number(paper) << " | " << report_number(ran) << " | ";
      if (measured)
        m << "[" << report_number(interval.lower, 3) << ", " << report_number(interval.upper, 3) << "] | "
          << (interval.contains(paper) ? "yes" : "no");
      else
        m << "- | -";
      m << " | " << report_number(emulated) << " |\n";
      rows.push_back({{"level", c.levels[l].name},
                      {"held_out", c.levels[l].held_out},
                      {"runs", lr.runs},
                      {"target", name},
                      {"paper", paper},
                      {"runs_mean", measured ? Json(ran) : Json()},
                      {"lower", measured ? Json(interval.lower) : Json()},
                      {"upper", measured ? Json(interval.upper) : Json()},
                      {"inside", measured ? Json(interval.contains(paper)) : Json()},
                      {"emulated", std::isnan(emulated) ? Json() : Json(emulated)}});
    }
  }
  j["rows"] = rows;
  write_report_text(files.md, m.str());
  write_report_text(files.json, j.dump(2) + "\n");
  return {files.md, files.json};
}

}  // namespace spudsim
