#pragma once
// Progress reporting and cancellation for long work in the core. The core knows no
// threads: a caller (command line or GUI worker thread) passes a callback and a flag.

#include <atomic>
#include <cstddef>
#include <functional>
#include <string>

namespace triact {

// Called with (done, total, what); total may be 0 when unknown.
using ProgressCallback = std::function<void(std::size_t done, std::size_t total, const std::string& what)>;

struct Progress {
  ProgressCallback callback;                 // may be empty
  const std::atomic<bool>* stop = nullptr;   // set to true to ask the work to stop

  void report(std::size_t done, std::size_t total, const std::string& what) const {
    if (callback) callback(done, total, what);
  }
  bool stopRequested() const { return stop != nullptr && stop->load(); }
};

}  // namespace triact
