#pragma once
// What the four calibration devices share: running their sweep and measuring each run, the three files
// of a report in its folder, a number written for people ("-" when there is none), and the results file
// of a finished sweep run.
#include <nlohmann/json_fwd.hpp>

#include <exception>
#include <string>
#include <vector>

#include "experiments/sweep.h"

namespace spudsim {

struct ReportFiles {
  std::string csv, md, json;  // out_dir/<stem>.csv, .md, .json
};
// Creates out_dir if needed.
ReportFiles report_files(const std::string& out_dir, const std::string& stem);

// Writes `text` to `path`; throws std::runtime_error naming the path if it cannot.
void write_report_text(const std::string& path, const std::string& text);

// `digits` significant digits; "-" for NaN and infinities.
std::string report_number(double v, int digits = 4);

// The results.h5 of a sweep run that finished; empty, with `error` saying why (the run's status and its
// log), when it did not.
std::string finished_results(const SweepRecord& record, std::string& error);

// One Run per record, in record order, with the record's value and seed, measured by
// `measure(results_path, run)` where the run finished; what `measure` throws becomes the run's error.
// Run has the fields value, seed and error (std::string, std::uint64_t, std::string).
template <typename Run, typename Measure>
std::vector<Run> measure_runs(const std::vector<SweepRecord>& records, Measure&& measure) {
  std::vector<Run> runs;
  for (const SweepRecord& record : records) {
    Run r;
    r.value = record.value;
    r.seed = record.seed;
    const std::string results = finished_results(record, r.error);
    if (!results.empty()) {
      try {
        measure(results, r);
      } catch (const std::exception& e) {
        r.error = e.what();
      }
    }
    runs.push_back(r);
  }
  return runs;
}

// A device's calibration: its sweep run, then `measure(records)`, marked stopped when a stop request
// ended the sweep before every run finished.
template <typename Measure>
auto calibrate_by_sweep(const SweepSpec& sweep, const SweepRunOptions& options, Measure&& measure) {
  const SweepOutcome outcome = run_sweep(sweep, options);
  auto c = measure(outcome.records);
  c.stopped = outcome.stopped;
  return c;
}

// Writes a report's three texts to its files; returns their paths (csv, md, json).
std::vector<std::string> write_report(const ReportFiles& files, const std::string& csv, const std::string& md,
                                      const nlohmann::json& json);

}  // namespace spudsim
