#pragma once
// Small robust statistics shared by the stages.

#include <algorithm>
#include <vector>

namespace triact {

// The upper median (the element at size() / 2 of the sorted values) of a non-empty vector;
// takes a copy, as it reorders.
template <typename T>
T upperMedian(std::vector<T> values) {
  const auto middle = values.begin() + static_cast<long>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

}  // namespace triact
