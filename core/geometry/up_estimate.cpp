#include "core/geometry/up_estimate.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <random>

namespace triact {

namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

std::optional<UpEstimate> estimateUp(const std::vector<Eigen::Vector3d>& all, const Camera& camera,
                                     double focal_baseline, const UpEstimateOptions& o) {
  const Eigen::Vector3d axis = camera.opticalAxis(), centre = camera.center();
  // Planes are fitted where stereo's noise is even: a plane X . n = d in the camera is the
  // plane w = (n / d) . (a, b, 1) in (a, b, w) = (x / z, y / z, 1 / z), and a disparity's
  // error is the same everywhere in w (a depth's grows with the square of the depth).
  std::vector<Eigen::Vector3d> abw;
  for (const auto& p : all) {
    const Eigen::Vector3d c = camera.toCamera(p);
    if (c.allFinite() && c.z() > 1.0) abw.emplace_back(c.x() / c.z(), c.y() / c.z(), 1.0 / c.z());
  }
  const double tolerance = o.inlier_px / focal_baseline;
  const size_t min_points = std::max<size_t>(30, static_cast<size_t>(o.min_fraction * static_cast<double>(abw.size())));
  auto residual = [&](const Eigen::Vector3d& g, const Eigen::Vector3d& q) {
    return std::abs(q.z() - (g.x() * q.x() + g.y() * q.y() + g.z()));
  };
  std::mt19937 rng(o.seed);
  std::vector<char> used(abw.size(), 0);
  std::vector<ScenePlane> planes;
  for (int k = 0; k < o.max_planes; ++k) {
    std::vector<size_t> left;
    for (size_t i = 0; i < abw.size(); ++i)
      if (!used[i]) left.push_back(i);
    if (left.size() < min_points) break;
    std::uniform_int_distribution<size_t> pick(0, left.size() - 1);
    Eigen::Vector3d best_g = Eigen::Vector3d::Zero();
    size_t best_count = 0;
    for (int it = 0; it < o.iterations; ++it) {
      Eigen::Matrix3d A;
      Eigen::Vector3d w;
      for (int r = 0; r < 3; ++r) {
        const Eigen::Vector3d& q = abw[left[pick(rng)]];
        A.row(r) << q.x(), q.y(), 1.0;
        w[r] = q.z();
      }
      if (std::abs(A.determinant()) < 1e-12) continue;
      const Eigen::Vector3d g = A.partialPivLu().solve(w);
      size_t count = 0;
      for (size_t i : left) count += residual(g, abw[i]) < tolerance;
      if (count > best_count) best_count = count, best_g = g;
    }
    if (best_count < min_points) break;
    // Least squares over the inliers.
    Eigen::Matrix3d AtA = Eigen::Matrix3d::Zero();
    Eigen::Vector3d Atw = Eigen::Vector3d::Zero();
    size_t count = 0;
    for (size_t i : left) {
      if (residual(best_g, abw[i]) >= tolerance) continue;
      const Eigen::Vector3d row(abw[i].x(), abw[i].y(), 1.0);
      AtA += row * row.transpose();
      Atw += row * abw[i].z();
      used[i] = 1;
      ++count;
    }
    const Eigen::Vector3d g = AtA.ldlt().solve(Atw);
    if (!g.allFinite() || !(g.norm() > 0.0)) continue;
    // n / d = g: the unit normal towards the camera is -g / |g| (camera coordinates).
    ScenePlane plane;
    plane.normal = camera.R.transpose() * (-g.normalized());
    plane.offset = plane.normal.dot(centre) - 1.0 / g.norm();
    plane.points = count;
    planes.push_back(plane);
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
    // A plane seen face on is a wall facing the camera, not the floor (see the header).
    if (!wall || std::abs(candidate.normal.dot(axis)) > o.max_face_on) continue;
    if (perpendicular + parallel <= best_perpendicular + best_parallel) continue;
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
