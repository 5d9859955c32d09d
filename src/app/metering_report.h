#pragma once
// What `spudsim run` prints after a metering run: the stage table, D, M1 and the multiples with their
// interval, and the summary's warnings (too few passages for a rate, strays), read back from the run's
// summary.json so the screen says exactly what the file does.
#include <ostream>
#include <string>

namespace spudsim {

// Throws std::runtime_error naming the file when summary.json cannot be read.
void print_metering_report(std::ostream& out, const std::string& summary_json_path);

}  // namespace spudsim
