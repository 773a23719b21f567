#include "app/cli/progress_printer.h"

#include <unistd.h>

#include <cstdio>
#include <ostream>

namespace triact::cli {

bool stderrIsTerminal() { return isatty(STDERR_FILENO) == 1; }

void ProgressPrinter::update(size_t done, size_t total, const std::string& what) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (printed_ && done != total && now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  char line[256];
  if (total > 0) {
    const double eta = done > 0 ? elapsed * (total - done) / done : 0.0;
    std::snprintf(line, sizeof(line), "\r%s: %zu/%zu (%3.0f%%), %.0f s left   ", what.c_str(), done, total,
                  100.0 * done / total, eta);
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
