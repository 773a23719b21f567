#include "core/sceneflow/clustering.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <nanoflann.hpp>
#include <numeric>
#include <opencv2/core/utility.hpp>

#include "core/util/error.h"
#include "core/util/statistics.h"

namespace triact {

namespace {

// nanoflann's view of the point list.
struct PointCloudAdaptor {
  const std::vector<Eigen::Vector3f>& points;
  size_t kdtree_get_point_count() const { return points.size(); }
  float kdtree_get_pt(size_t i, size_t dim) const { return points[i][static_cast<int>(dim)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, PointCloudAdaptor>,
                                                   PointCloudAdaptor, 3, uint32_t>;

int findRoot(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

}  // namespace

void ClusteringOptions::check() const {
  auto fail = [](const std::string& o, const std::string& e) { throw Error("clustering option " + o + ": expected " + e); };
  if (!(max_distance_mm > 0.0)) fail("max_distance_mm", "a positive distance");
  if (!(max_velocity_difference_mm_s > 0.0)) fail("max_velocity_difference_mm_s", "a positive speed");
  if (min_points < 1) fail("min_points", "at least 1");
  if (neighbours < 1) fail("neighbours", "at least 1");
  if (!(max_semi_axis_mm > 0.0)) fail("max_semi_axis_mm", "a positive length");
  if (!(max_rigid_semi_axis_mm >= max_semi_axis_mm)) fail("max_rigid_semi_axis_mm", "at least max_semi_axis_mm");
  if (!(split_velocity_difference_mm_s >= 0.0)) fail("split_velocity_difference_mm_s", "a speed >= 0");
  if (!(axis_sigmas > 0.0)) fail("axis_sigmas", "a positive factor");
  if (!(min_axis_mm > 0.0)) fail("min_axis_mm", "a positive length");
}

std::vector<std::vector<int>> clusterPoints(const std::vector<Eigen::Vector3f>& positions,
                                            const std::vector<Eigen::Vector3f>& velocities,
                                            const ClusteringOptions& o) {
  o.check();
  const int n = static_cast<int>(positions.size());
  std::vector<std::vector<int>> clusters;
  if (n == 0) return clusters;
  PointCloudAdaptor adaptor{positions};
  KdTree tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  tree.buildIndex();
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  const float radius2 = static_cast<float>(o.max_distance_mm * o.max_distance_mm);
  const float dv2 = static_cast<float>(o.max_velocity_difference_mm_s * o.max_velocity_difference_mm_s);
  const size_t k = static_cast<size_t>(std::min(n, o.neighbours + 1));
  // The neighbour searches in parallel, then the joins in a fixed order (the same components
  // whatever the threads).
  std::vector<uint32_t> neighbours(k * n);
  std::vector<float> distances2(k * n);
  std::vector<uint32_t> found(n);
  cv::parallel_for_(cv::Range(0, n), [&](const cv::Range& range) {
    for (int i = range.start; i < range.end; ++i)
      found[i] = static_cast<uint32_t>(
          tree.knnSearch(positions[i].data(), k, neighbours.data() + k * i, distances2.data() + k * i));
  });
  for (int i = 0; i < n; ++i) {
    for (size_t h = 0; h < found[i]; ++h) {
      const int j = static_cast<int>(neighbours[k * i + h]);
      if (j == i || distances2[k * i + h] > radius2) continue;
      if ((velocities[i] - velocities[j]).squaredNorm() > dv2) continue;
      const int a = findRoot(parent, i), b = findRoot(parent, j);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  }
  std::vector<int> index_of_root(n, -1);
  for (int i = 0; i < n; ++i) {
    const int root = findRoot(parent, i);
    if (index_of_root[root] < 0) {
      index_of_root[root] = static_cast<int>(clusters.size());
      clusters.emplace_back();
    }
    clusters[index_of_root[root]].push_back(i);
  }
  // Split long components into pieces of at most 2 max_semi_axis_mm in every direction:
  // halve across the major axis, again and again.
  std::vector<std::vector<int>> pieces;
  std::vector<std::vector<int>> todo;
  for (auto& c : clusters)
    if (static_cast<int>(c.size()) >= o.min_points) todo.push_back(std::move(c));
  while (!todo.empty()) {
    std::vector<int> c = std::move(todo.back());
    todo.pop_back();
    Eigen::Vector3f mean = Eigen::Vector3f::Zero();
    for (int i : c) mean += positions[i];
    mean /= static_cast<float>(c.size());
    Eigen::Matrix3f cov = Eigen::Matrix3f::Zero();
    for (int i : c) cov += (positions[i] - mean) * (positions[i] - mean).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> eig(cov / static_cast<float>(c.size()));
    const Eigen::Vector3f axis = eig.eigenvectors().col(2);
    float lo = std::numeric_limits<float>::max(), hi = -lo;
    for (int i : c) {
      const float s = (positions[i] - mean).dot(axis);
      lo = std::min(lo, s);
      hi = std::max(hi, s);
    }
    if (hi - lo <= 2.0 * o.max_semi_axis_mm) {
      pieces.push_back(std::move(c));
      continue;
    }
    std::vector<int> first, second;
    const float middle = 0.5f * (lo + hi);
    for (int i : c) ((positions[i] - mean).dot(axis) < middle ? first : second).push_back(i);
    // A long piece whose halves move alike is one rigid object (a torso swaying, a box on
    // a conveyor) and stays whole up to max_rigid_semi_axis_mm; one whose ends move
    // differently (an arm swinging from the shoulder) is cut.
    if (hi - lo <= 2.0 * o.max_rigid_semi_axis_mm && !first.empty() && !second.empty()) {
      Eigen::Vector3f v1 = Eigen::Vector3f::Zero(), v2 = Eigen::Vector3f::Zero();
      for (int i : first) v1 += velocities[i];
      for (int i : second) v2 += velocities[i];
      v1 /= static_cast<float>(first.size());
      v2 /= static_cast<float>(second.size());
      if ((v1 - v2).norm() < o.split_velocity_difference_mm_s) {
        pieces.push_back(std::move(c));
        continue;
      }
    }
    for (auto* half : {&first, &second})
      if (!half->empty()) todo.push_back(std::move(*half));
  }
  clusters = std::move(pieces);
  clusters.erase(std::remove_if(clusters.begin(), clusters.end(),
                                [&](const std::vector<int>& c) { return static_cast<int>(c.size()) < o.min_points; }),
                 clusters.end());
  std::sort(clusters.begin(), clusters.end(),
            [](const std::vector<int>& a, const std::vector<int>& b) { return a.size() > b.size(); });
  return clusters;
}

Ellipsoid fitEllipsoid(const std::vector<Eigen::Vector3f>& positions, const std::vector<int>& members,
                       const Eigen::Matrix3d& R0, const Eigen::Vector3d& t0, const ClusteringOptions& o) {
  // In cam0's frame: x, y in the image plane, z along the depth axis.
  std::vector<Eigen::Vector3d> local;
  local.reserve(members.size());
  for (int i : members) local.push_back(R0 * positions[i].cast<double>() + t0);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : local) mean += p;
  mean /= static_cast<double>(local.size());
  // Depth is the noisy coordinate: its median is the robust centre.
  std::vector<double> z;
  for (const auto& p : local) z.push_back(p.z());
  const double z_median = upperMedian(std::move(z));
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  double var_z = 0.0;
  for (const auto& p : local) {
    const Eigen::Vector2d d = p.head<2>() - mean.head<2>();
    cov += d * d.transpose();
    var_z += (p.z() - z_median) * (p.z() - z_median);
  }
  cov /= static_cast<double>(local.size());
  var_z /= static_cast<double>(local.size());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  const Eigen::Vector2d major = eig.eigenvectors().col(1);
  Ellipsoid e;
  e.reference = R0;
  e.theta = std::atan2(major.y(), major.x());
  const double k = o.axis_sigmas, min_axis = o.min_axis_mm;
  const double a = std::max(min_axis, k * std::sqrt(std::max(0.0, eig.eigenvalues()[1])));
  const double b = std::max(min_axis, k * std::sqrt(std::max(0.0, eig.eigenvalues()[0])));
  // The depth spread is mostly stereo noise: the depth axis is taken between half the
  // smaller lateral axis and the smaller lateral axis.
  const double c = std::clamp(k * std::sqrt(var_z), 0.5 * b, b);
  e.axes = Eigen::Vector3d(a, b, c);
  const Eigen::Vector3d centre(mean.x(), mean.y(), z_median + 0.5 * c);
  e.center = R0.transpose() * (centre - t0);
  return e;
}

}  // namespace triact
