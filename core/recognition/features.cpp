#include "core/recognition/features.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace triact {

namespace {

struct Motion {
  double speed_mean = 0, speed_std = 0, path = 0, straightness = 0, turning = 0, height = 0;
};

// The window with each inner point averaged with its neighbours: the tracker's jitter of a few
// centimetres per frame would otherwise dominate speed and turning.
Window smoothed(const Window& w) {
  Window s = w;
  for (size_t i = 1; i + 1 < w.points.size(); ++i)
    s.points[i] = 0.25 * w.points[i - 1] + 0.5 * w.points[i] + 0.25 * w.points[i + 1];
  return s;
}

Motion motionOf(const Window& raw, const Eigen::Vector3d& up, const Eigen::Vector3d& origin) {
  const Window w = smoothed(raw);
  Motion m;
  const size_t n = w.points.size();
  if (n == 0) return m;
  std::vector<double> speeds;
  for (size_t i = 1; i < n; ++i) {
    const double step = (w.points[i] - w.points[i - 1]).norm();
    const double dt = std::max(1e-3, w.times[i] - w.times[i - 1]);
    speeds.push_back(step / dt);
    m.path += step;
  }
  if (!speeds.empty()) {
    for (double s : speeds) m.speed_mean += s;
    m.speed_mean /= static_cast<double>(speeds.size());
    for (double s : speeds) m.speed_std += (s - m.speed_mean) * (s - m.speed_mean);
    m.speed_std = std::sqrt(m.speed_std / static_cast<double>(speeds.size()));
  }
  m.straightness = m.path > 1e-6 ? (w.points.back() - w.points.front()).norm() / m.path : 0.0;
  // Mean turning angle between successive steps longer than 2 mm (shorter ones are noise).
  int turns = 0;
  for (size_t i = 2; i < n; ++i) {
    const Eigen::Vector3d a = w.points[i - 1] - w.points[i - 2], b = w.points[i] - w.points[i - 1];
    if (a.norm() < 2.0 || b.norm() < 2.0) continue;
    m.turning += std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
    ++turns;
  }
  if (turns > 0) m.turning /= turns;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : w.points) mean += p;
  mean /= static_cast<double>(n);
  m.height = (mean - origin).dot(up);
  return m;
}

Eigen::Vector3d meanOf(const Trajectory& t) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : t) mean += p;
  return t.empty() ? mean : Eigen::Vector3d(mean / static_cast<double>(t.size()));
}

// Heights are measured from the mean of the action locations: the workpiece.
Eigen::Vector3d workpiece(const Task& task) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& a : task.actions) c += a.location;
  return task.actions.empty() ? c : Eigen::Vector3d(c / static_cast<double>(task.actions.size()));
}

}  // namespace

double nearestLocationDistance(const Eigen::Vector3d& p, const Task& task) {
  double nearest = task.actions.empty() ? 0.0 : std::numeric_limits<double>::max();
  for (const auto& a : task.actions) nearest = std::min(nearest, (p - a.location).norm());
  return nearest;
}

Eigen::Vector3d newestPosition(const Trajectory& t) {
  const size_t n = t.size();
  if (n == 0) return Eigen::Vector3d::Zero();
  return n == 1 ? t[0] : Eigen::Vector3d(0.5 * (t[n - 1] + t[n - 2]));
}

int featureCount(const Task& task, FeatureSet set) {
  switch (set) {
    case FeatureSet::kMotion: return 6;
    case FeatureSet::kSpatial: return 8 + static_cast<int>(task.actions.size());
    case FeatureSet::kDistance: return 3;
  }
  return 0;
}

std::vector<float> windowFeatures(const Window& window, const Task& task, const Eigen::Vector3d& up, FeatureSet set) {
  const Motion m = motionOf(window, up, workpiece(task));
  const Eigen::Vector3d mean = meanOf(window.points);
  std::vector<float> f;
  if (set == FeatureSet::kDistance) {
    f = {static_cast<float>(nearestLocationDistance(mean, task)), static_cast<float>(m.speed_mean),
         static_cast<float>(m.height)};
    return f;
  }
  f = {static_cast<float>(m.speed_mean), static_cast<float>(m.speed_std), static_cast<float>(m.path),
       static_cast<float>(m.straightness), static_cast<float>(m.turning), static_cast<float>(m.height)};
  if (set == FeatureSet::kSpatial) {
    for (const auto& a : task.actions) f.push_back(static_cast<float>((mean - a.location).norm()));
    // Where the window ends: the mean lags half a window behind a hand that leaves.
    const Eigen::Vector3d newest = newestPosition(window.points);
    f.push_back(static_cast<float>(nearestLocationDistance(newest, task)));
    f.push_back(static_cast<float>((newest - workpiece(task)).dot(up)));
  }
  return f;
}

}  // namespace triact
