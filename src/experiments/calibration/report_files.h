#pragma once
// What the calibration devices' reports share: the three files of a report in its folder, a number
// written for people ("-" when there is none), and the results file of a finished sweep run.
#include <string>

#include "experiments/sweep.h"

namespace spudsim {

struct ReportFiles {
  std::string csv, md, json;   // out_dir/<stem>.csv, .md, .json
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

}  // namespace spudsim
