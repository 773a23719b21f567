#include "core/recognition/ldt.h"

#include <algorithm>

namespace triact {

int ldtDistance(const Trajectory& a, const Trajectory& b, double epsilon_mm) {
  const double eps2 = epsilon_mm * epsilon_mm;
  // One row of the dynamic programme at a time.
  std::vector<int> previous(b.size() + 1), current(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) previous[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    current[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      const int substitute = previous[j - 1] + ((a[i - 1] - b[j - 1]).squaredNorm() < eps2 ? 0 : 1);
      current[j] = std::min({substitute, previous[j] + 1, current[j - 1] + 1});
    }
    std::swap(previous, current);
  }
  return previous[b.size()];
}

double ldtSimilarity(const Trajectory& a, const Trajectory& b, double epsilon_mm) {
  const size_t longer = std::max(a.size(), b.size());
  if (longer == 0) return 1.0;
  return 1.0 - static_cast<double>(ldtDistance(a, b, epsilon_mm)) / static_cast<double>(longer);
}

Trajectory centred(const Trajectory& t) {
  if (t.empty()) return t;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : t) mean += p;
  mean /= static_cast<double>(t.size());
  Trajectory out;
  out.reserve(t.size());
  for (const auto& p : t) out.push_back(p - mean);
  return out;
}

}  // namespace triact
