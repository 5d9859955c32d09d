#pragma once
// Progress of a run on stderr: a bar redrawn at most 5 times a second on a terminal, fitted to its width,
// or, when stderr is not a terminal (a log file, CI) or with --quiet, one line at every further 10 % of
// the run. Both carry thermo-style numbers (LIGGGHTS' thermo output) when the caller gives them.
#include <chrono>
#include <cstdint>
#include <functional>
#include <ostream>
#include <string>

namespace spudsim {

// The state's numbers a progress line shows.
struct ProgressThermo {
  std::size_t potatoes = 0, contacts = 0;
  double kinetic_energy = 0.0;  // J, translational and rotational
};

class ProgressReporter {
 public:
  enum class Mode { kBar, kLines };
  // columns: the bar's line never exceeds it (terminal_columns() for stderr's terminal).
  ProgressReporter(std::ostream& out, Mode mode, int columns = 80) : out_(out), mode_(mode), columns_(columns) {}

  // time and duration: simulated s; step of total_steps (a restart begins part way). `thermo`, when
  // given, is called only for the lines and bars that are drawn (a sum over the clumps costs a step's
  // fraction, 5 times a second at most).
  void update(double time, double duration, std::uint64_t step, std::uint64_t total_steps,
              const std::function<ProgressThermo()>& thermo = {});
  // Ends the bar's line.
  void finish();
  // A message line (e.g. a fill pass): clears the bar, prints the line; the bar is redrawn at the next update.
  void message(const std::string& line);

 private:
  using Clock = std::chrono::steady_clock;
  std::ostream& out_;
  Mode mode_;
  int columns_;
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
// stderr's terminal width (TIOCGWINSZ), else $COLUMNS, else 80.
int terminal_columns();
// The bar's line for a given width: "[###...]  57.1 %  t 8.000 / 14.000 s  ..." cut to `columns` - 1.
std::string progress_bar_line(double fraction, const std::string& numbers, int columns);

}  // namespace spudsim
