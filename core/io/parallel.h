#pragma once
// Runs work(i) for i in [0, n) on OpenCV's thread pool; a triact::Error thrown by any item
// is rethrown here (the first in index order), so errors keep naming their file.

#include <functional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/util/error.h"

namespace triact {

inline void parallelEach(int n, const std::function<void(int)>& work) {
  std::vector<std::string> errors(static_cast<size_t>(n));
  cv::parallel_for_(cv::Range(0, n), [&](const cv::Range& r) {
    for (int i = r.start; i < r.end; ++i) {
      try {
        work(i);
      } catch (const Error& e) {
        errors[static_cast<size_t>(i)] = e.what();
      }
    }
  });
  for (const auto& e : errors)
    if (!e.empty()) throw Error(e);
}

}  // namespace triact
