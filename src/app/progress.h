#pragma once
// Progress of a run on stderr: a bar redrawn at most 5 times a second on a terminal, or, when stderr is
// not a terminal (a log file, CI) or with --quiet, one line at every further 10 % of the run.
#include <chrono>
#include <cstdint>
#include <ostream>
#include <string>

namespace spudsim {

class ProgressReporter {
 public:
  enum class Mode { kBar, kLines };
  ProgressReporter(std::ostream& out, Mode mode) : out_(out), mode_(mode) {}

  // time and duration: simulated s; step of total_steps (a restart begins part way).
  void update(double time, double duration, std::uint64_t step, std::uint64_t total_steps);
  // Ends the bar's line.
  void finish();
  // A message line (e.g. a fill pass): clears the bar, prints the line; the bar is redrawn at the next update.
  void message(const std::string& line);

 private:
  using Clock = std::chrono::steady_clock;
  std::ostream& out_;
  Mode mode_;
  // The rate is measured from the first update, so setup time (World, results file) does not count.
  bool started_ = false;
  Clock::time_point start_{};
  std::uint64_t start_step_ = 0;
  Clock::time_point last_draw_{};
  int next_decile_ = 1;  // kLines: the next 10 % mark to print
  bool drawn_ = false;
};

// Bar on a terminal unless quiet; lines otherwise.
ProgressReporter::Mode progress_mode(bool quiet);

}  // namespace spudsim
