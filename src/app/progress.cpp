#include "app/progress.h"

#include <unistd.h>

#include <cstdio>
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

}  // namespace

ProgressReporter::Mode progress_mode(bool quiet) {
  return (!quiet && isatty(STDERR_FILENO)) ? ProgressReporter::Mode::kBar : ProgressReporter::Mode::kLines;
}

void ProgressReporter::update(double time, double duration, std::uint64_t step, std::uint64_t total_steps) {
  const auto now = Clock::now();
  if (!started_) {
    started_ = true;
    start_ = now;
    start_step_ = step;
  }
  const double fraction = total_steps > 0 ? double(step) / double(total_steps) : 1.0;
  const double elapsed = std::chrono::duration<double>(now - start_).count();      // s
  const double rate = elapsed > 0.0 ? double(step - start_step_) / elapsed : 0.0;  // steps/s
  const double left = rate > 0.0 ? double(total_steps - step) / rate : -1.0;       // s
  char line[160];
  if (mode_ == Mode::kBar) {
    if (drawn_ && now - last_draw_ < std::chrono::milliseconds(200) && step != total_steps) return;
    constexpr int kWidth = 30;
    const int filled = int(fraction * kWidth);
    const std::string bar = std::string(std::size_t(filled), '#') + std::string(std::size_t(kWidth - filled), '.');
    std::snprintf(line, sizeof line, "\r[%s] %5.1f %%  t %.3f / %.3f s  %.0f steps/s  %s left ", bar.c_str(),
                  100.0 * fraction, time, duration, rate, clock_text(left).c_str());
    out_ << line << std::flush;
    last_draw_ = now;
    drawn_ = true;
    return;
  }
  if (next_decile_ > 10 || fraction * 10.0 < next_decile_) return;
  while (next_decile_ <= 10 && fraction * 10.0 >= next_decile_) ++next_decile_;
  std::snprintf(line, sizeof line, "%5.1f %%  t %.3f / %.3f s  %.0f steps/s  %s left\n", 100.0 * fraction, time,
                duration, rate, clock_text(left).c_str());
  out_ << line << std::flush;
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
