#pragma once
// Progress on stderr for long commands: one line rewritten in place, at most ten times a
// second, only when stderr is a terminal or --progress was given.

#include <chrono>
#include <iosfwd>
#include <string>

#include "core/util/progress.h"

namespace triact::cli {

class ProgressPrinter {
 public:
  ProgressPrinter(std::ostream& err, bool enabled) : err_(err), enabled_(enabled) {}
  ~ProgressPrinter() { finish(); }
  void update(size_t done, size_t total, const std::string& what);
  void finish();
  ProgressCallback callback() {
    return [this](size_t d, size_t t, const std::string& w) { update(d, t, w); };
  }

 private:
  std::ostream& err_;
  bool enabled_;
  bool printed_ = false;
  std::chrono::steady_clock::time_point last_{};
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

// True when standard error is a terminal.
bool stderrIsTerminal();

}  // namespace triact::cli
