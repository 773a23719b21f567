#include "app/cli/progress_printer.h"

#include <unistd.h>

#include <cstdio>
#include <ostream>

namespace triact::cli {

bool stderrIsTerminal() { return isatty(STDERR_FILENO) == 1; }

void ProgressPrinter::update(size_t done, size_t total, const std::string& what) {
  if (!enabled_) return;
  const auto now = now_();
  // A new phase began right after the previous one's last update; its count starts where that
  // one's ended, or at 0 when it goes back.
  if (what != what_ || done < done_) {
    phase_start_ = seen_;
    phase_done_ = done < done_ ? 0 : done_;
  }
  what_ = what;
  done_ = done;
  seen_ = now;
  if (printed_ && done != total && now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - phase_start_).count();
  char line[256];
  if (total > 0 && done > phase_done_ && done <= total) {
    const double eta = elapsed * static_cast<double>(total - done) / static_cast<double>(done - phase_done_);
    std::snprintf(line, sizeof(line), "\r%s: %zu/%zu (%3.0f%%), %.0f s left   ", what.c_str(), done, total,
                  100.0 * done / total, eta);
  } else if (total > 0) {
    std::snprintf(line, sizeof(line), "\r%s: %zu/%zu (%3.0f%%)   ", what.c_str(), done, total, 100.0 * done / total);
  } else {
    std::snprintf(line, sizeof(line), "\r%s: %zu   ", what.c_str(), done);
  }
  err_ << line << std::flush;
  printed_ = true;
}

void ProgressPrinter::finish() {
  if (enabled_ && printed_) err_ << "\n" << std::flush;
  printed_ = false;
}

}  // namespace triact::cli
