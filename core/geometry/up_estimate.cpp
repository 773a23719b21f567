#include "core/geometry/up_estimate.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <random>

namespace triact {

namespace {

constexpr double kPi = 3.14159265358979323846;

// The least-squares plane through `points` at `indices`, its normal towards `centre`.
ScenePlane fitPlane(const std::vector<Eigen::Vector3d>& points, const std::vector<size_t>& indices,
                    const Eigen::Vector3d& centre) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (size_t i : indices) mean += points[i];
  mean /= static_cast<double>(indices.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (size_t i : indices) cov += (points[i] - mean) * (points[i] - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  ScenePlane plane;
  plane.normal = eig.eigenvectors().col(0).normalized();
  if (plane.normal.dot(centre - mean) < 0.0) plane.normal = -plane.normal;
  plane.offset = plane.normal.dot(mean);
  plane.points = indices.size();
  return plane;
}

}  // namespace

std::optional<UpEstimate> estimateUp(const std::vector<Eigen::Vector3d>& all, const Eigen::Vector3d& centre,
                                     const UpEstimateOptions& o) {
  std::vector<Eigen::Vector3d> points;
  for (const auto& p : all)
    if (p.allFinite()) points.push_back(p);
  const size_t min_points = std::max<size_t>(30, static_cast<size_t>(o.min_fraction * static_cast<double>(points.size())));
  std::mt19937 rng(o.seed);
  std::vector<char> used(points.size(), 0);
  std::vector<ScenePlane> planes;
  for (int k = 0; k < o.max_planes; ++k) {
    std::vector<size_t> left;
    for (size_t i = 0; i < points.size(); ++i)
      if (!used[i]) left.push_back(i);
    if (left.size() < min_points) break;
    std::uniform_int_distribution<size_t> pick(0, left.size() - 1);
    Eigen::Vector3d best_n = Eigen::Vector3d::Zero();
    double best_d = 0.0;
    size_t best_count = 0;
    for (int it = 0; it < o.iterations; ++it) {
      const Eigen::Vector3d& a = points[left[pick(rng)]];
      const Eigen::Vector3d& b = points[left[pick(rng)]];
      const Eigen::Vector3d& c = points[left[pick(rng)]];
      const Eigen::Vector3d n = (b - a).cross(c - a);
      if (!(n.norm() > 1e-6)) continue;
      const Eigen::Vector3d u = n.normalized();
      const double d = u.dot(a);
      size_t count = 0;
      for (size_t i : left) count += std::abs(u.dot(points[i]) - d) < o.inlier_mm;
      if (count > best_count) best_count = count, best_n = u, best_d = d;
    }
    if (best_count < min_points) break;
    std::vector<size_t> inliers;
    for (size_t i : left)
      if (std::abs(best_n.dot(points[i]) - best_d) < o.inlier_mm) inliers.push_back(i);
    for (size_t i : inliers) used[i] = 1;
    planes.push_back(fitPlane(points, inliers, centre));
  }
  // Each plane's direction as a candidate for up: the structure perpendicular to it (walls,
  // if it is up) and parallel to it (floor, bench, shelves).
  const double cos_parallel = std::cos(o.parallel_deg * kPi / 180.0), sin_perpendicular = std::sin(o.perpendicular_deg * kPi / 180.0);
  std::optional<UpEstimate> best;
  size_t best_perpendicular = 0, best_parallel = 0;
  for (const ScenePlane& candidate : planes) {
    size_t perpendicular = 0, parallel = 0;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    const ScenePlane* wall = nullptr;
    std::vector<ScenePlane> from;
    for (const ScenePlane& p : planes) {
      const double c = candidate.normal.dot(p.normal);
      if (c > cos_parallel) {
        parallel += p.points;
        mean += static_cast<double>(p.points) * p.normal;
        from.push_back(p);
      } else if (std::abs(c) < sin_perpendicular) {
        perpendicular += p.points;
        if (!wall || p.points > wall->points) wall = &p;
      }
    }
    if (perpendicular < best_perpendicular || (perpendicular == best_perpendicular && parallel <= best_parallel)) continue;
    if (!wall) continue;
    // The horizontal planes' normal, made exactly perpendicular to the largest wall (seen
    // face on, its normal is the better measured).
    Eigen::Vector3d up = mean.normalized();
    up = (up - up.dot(wall->normal) * wall->normal).normalized();
    from.push_back(*wall);
    best = UpEstimate{up, from};
    best_perpendicular = perpendicular;
    best_parallel = parallel;
  }
  return best;
}

}  // namespace triact
