#include "app/progress.h"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace spudsim {

namespace {

std::string clock_text(double seconds) {
  if (!(seconds >= 0.0) || seconds > 1e7) return "--:--";
  const long s = long(seconds + 0.5);
  char text[32];
  if (s >= 3600) {
    std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  } else {
    std::snprintf(text, sizeof text, "%ld:%02ld", s / 60, s % 60);
  }
  return text;
}

// "t 8.000 / 14.000 s  310 potatoes  1352 contacts  KE 0.0123 J  2700 steps/s  0:14 left".
std::string numbers_text(double fraction, double time, double duration, double rate, double left,
                         const ProgressThermo* thermo) {
  char text[256];
  int n = std::snprintf(text, sizeof text, "%5.1f %%  t %.3f / %.3f s", 100.0 * fraction, time, duration);
  if (thermo != nullptr)
    n += std::snprintf(text + n, sizeof text - std::size_t(n), "  %zu potatoes  %zu contacts  KE %.3g J",
                       thermo->potatoes, thermo->contacts, thermo->kinetic_energy);
  std::snprintf(text + n, sizeof text - std::size_t(n), "  %.0f steps/s  %s left", rate, clock_text(left).c_str());
  return text;
}

}  // namespace

int terminal_columns() {
  winsize w{};
  if (ioctl(STDERR_FILENO, TIOCGWINSZ, &w) == 0 && w.ws_col > 0) return int(w.ws_col);
  if (const char* c = std::getenv("COLUMNS")) {
    const int n = std::atoi(c);
    if (n > 0) return n;
  }
  return 80;
}

std::string progress_bar_line(double fraction, const std::string& numbers, int columns) {
  // The last column stays empty: a line that fills it wraps on some terminals, and each redraw then
  // becomes a new line.
  const int room = std::max(1, columns - 1);
  const int bar = std::min(30, room - int(numbers.size()) - 3);  // "[" bar "] "
  if (bar < 5) return numbers.substr(0, std::size_t(room));
  const int filled = std::clamp(int(fraction * bar), 0, bar);
  return "[" + std::string(std::size_t(filled), '#') + std::string(std::size_t(bar - filled), '.') + "] " + numbers;
}

ProgressReporter::Mode progress_mode(bool quiet) {
  return (!quiet && isatty(STDERR_FILENO)) ? ProgressReporter::Mode::kBar : ProgressReporter::Mode::kLines;
}

void ProgressReporter::update(double time, double duration, std::uint64_t step, std::uint64_t total_steps,
                              const std::function<ProgressThermo()>& thermo) {
  const auto now = Clock::now();
  if (!started_) {
    started_ = true;
    start_ = now;
    start_step_ = step;
  }
  const double fraction = total_steps > 0 ? double(step) / double(total_steps) : 1.0;
  if (mode_ == Mode::kBar) {
    if (drawn_ && now - last_draw_ < std::chrono::milliseconds(200) && step != total_steps) return;
  } else {
    if (next_decile_ > 10 || fraction * 10.0 < next_decile_) return;
    while (next_decile_ <= 10 && fraction * 10.0 >= next_decile_) ++next_decile_;
  }
  const double elapsed = std::chrono::duration<double>(now - start_).count();      // s
  const double rate = elapsed > 0.0 ? double(step - start_step_) / elapsed : 0.0;  // steps/s
  const double left = rate > 0.0 ? double(total_steps - step) / rate : -1.0;       // s
  ProgressThermo numbers;
  if (thermo) numbers = thermo();
  const std::string text = numbers_text(fraction, time, duration, rate, left, thermo ? &numbers : nullptr);
  if (mode_ == Mode::kBar) {
    out_ << "\r" << progress_bar_line(fraction, text, columns_) << "\033[K" << std::flush;
    last_draw_ = now;
    drawn_ = true;
    return;
  }
  out_ << text << "\n" << std::flush;
}

void ProgressReporter::message(const std::string& line) {
  if (mode_ == Mode::kBar && drawn_) out_ << "\r\033[K";
  out_ << line << "\n" << std::flush;
  drawn_ = false;  // redraw at the next update, whatever the time since the last draw
}

void ProgressReporter::finish() {
  if (mode_ == Mode::kBar && drawn_) out_ << "\n" << std::flush;
  drawn_ = false;
}

}  // namespace spudsim
