#pragma once
// Progress on stderr for long commands: one line rewritten in place, at most ten times a
// second, only when stderr is a terminal or --progress was given. The time left is that of
// the current phase (what is being done: one sequence of several, say), from its own start:
// a new phase begins when `what` changes or the count goes back.

#include <chrono>
#include <functional>
#include <iosfwd>
#include <string>
#include <utility>

#include "core/util/progress.h"

namespace triact::cli {

class ProgressPrinter {
 public:
  using Clock = std::chrono::steady_clock;
  // `now` is the clock (tests give one of their own).
  ProgressPrinter(std::ostream& err, bool enabled, std::function<Clock::time_point()> now = Clock::now)
      : err_(err), enabled_(enabled), now_(std::move(now)), phase_start_(now_()), seen_(phase_start_) {}
  ~ProgressPrinter() { finish(); }
  void update(size_t done, size_t total, const std::string& what);
  void finish();
  ProgressCallback callback() {
    return [this](size_t d, size_t t, const std::string& w) { update(d, t, w); };
  }

 private:
  std::ostream& err_;
  bool enabled_;
  std::function<Clock::time_point()> now_;
  bool printed_ = false;
  Clock::time_point last_{};       // when the line was last printed
  Clock::time_point phase_start_;  // when the current phase began
  Clock::time_point seen_;         // the last update, printed or not
  std::string what_;
  size_t done_ = 0;        // the last update's count
  size_t phase_done_ = 0;  // the count when the current phase began
};

// True when standard error is a terminal.
bool stderrIsTerminal();

}  // namespace triact::cli
