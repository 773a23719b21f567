#include "core/sceneflow/clustering.h"

#include <gtest/gtest.h>

#include <random>

namespace triact {
namespace {

// A blob of n points around `centre` (a flat patch facing the camera with depth noise),
// all moving with `velocity`.
void addBlob(const Eigen::Vector3f& centre, const Eigen::Vector3f& velocity, float half_width, float half_height,
             std::vector<Eigen::Vector3f>* positions, std::vector<Eigen::Vector3f>* velocities, std::mt19937& rng) {
  std::normal_distribution<float> depth_noise(0.f, 15.f), speed_noise(0.f, 20.f);
  for (float y = -half_height; y <= half_height; y += 8.f)
    for (float x = -half_width; x <= half_width; x += 8.f) {
      positions->push_back(centre + Eigen::Vector3f(x, y, depth_noise(rng)));
      velocities->push_back(velocity + Eigen::Vector3f(speed_noise(rng), speed_noise(rng), 0.f));
    }
}

TEST(Clustering, SeparatesTwoObjectsMovingApart) {
  std::mt19937 rng(1);
  std::vector<Eigen::Vector3f> p, v;
  // Side by side, touching, but moving in opposite directions.
  addBlob({-60, 0, 2500}, {-400, 0, 0}, 55, 55, &p, &v, rng);
  const size_t first = p.size();
  addBlob({60, 0, 2500}, {400, 0, 0}, 55, 55, &p, &v, rng);
  const auto clusters = clusterPoints(p, v, ClusteringOptions{});
  ASSERT_EQ(clusters.size(), 2u);
  for (const auto& c : clusters) {
    const bool left = c.front() < static_cast<int>(first);
    for (int i : c) EXPECT_EQ(i < static_cast<int>(first), left);  // no point of the other object
  }
}

TEST(Clustering, MergesOneObjectsPointsAndFitsItsEllipsoid) {
  std::mt19937 rng(2);
  std::vector<Eigen::Vector3f> p, v;
  addBlob({100, -50, 3000}, {0, 300, 0}, 90, 40, &p, &v, rng);
  const auto clusters = clusterPoints(p, v, ClusteringOptions{});
  ASSERT_EQ(clusters.size(), 1u);
  EXPECT_EQ(clusters[0].size(), p.size());
  const Ellipsoid e = fitEllipsoid(p, clusters[0], Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), {});
  EXPECT_NEAR(e.center.x(), 100.0, 5.0);
  EXPECT_NEAR(e.center.y(), -50.0, 5.0);
  EXPECT_GT(e.center.z(), 3000.0);  // pushed back from the visible surface
  EXPECT_NEAR(std::abs(std::cos(e.theta)), 1.0, 0.05);  // the long axis along x
  EXPECT_GT(e.axes.x(), e.axes.y());
  EXPECT_NEAR(e.axes.x(), 2.0 * 90.0 / std::sqrt(3.0), 15.0);  // 2 sigma of a uniform spread
}

TEST(Clustering, LongObjectsAreSplitIntoBodyPartSizedPieces) {
  std::mt19937 rng(3);
  std::vector<Eigen::Vector3f> p, v;
  addBlob({0, 0, 2500}, {200, 0, 0}, 300, 40, &p, &v, rng);  // a 600 mm arm
  const ClusteringOptions o;
  const auto clusters = clusterPoints(p, v, o);
  EXPECT_EQ(clusters.size(), 4u);  // halved twice: 150 mm pieces
  size_t total = 0;
  for (const auto& c : clusters) {
    float lo = 1e9f, hi = -1e9f;
    for (int i : c) lo = std::min(lo, p[i].x()), hi = std::max(hi, p[i].x());
    EXPECT_LE(hi - lo, 2.0 * o.max_semi_axis_mm);
    total += c.size();
  }
  EXPECT_EQ(total, p.size());
}

TEST(Clustering, RigidObjectsStayWholeWhenAskedTo) {
  std::mt19937 rng(5);
  std::vector<Eigen::Vector3f> rigid_p, rigid_v, arm_p, arm_v;
  addBlob({0, 0, 2500}, {200, 0, 0}, 180, 40, &rigid_p, &rigid_v, rng);  // 360 mm, moving as one
  addBlob({0, 0, 2500}, {0, 0, 0}, 180, 40, &arm_p, &arm_v, rng);
  for (size_t i = 0; i < arm_p.size(); ++i) arm_v[i] = Eigen::Vector3f(0, 2.0f * (arm_p[i].x() + 180.f), 0);  // swinging
  ClusteringOptions o;
  o.split_velocity_difference_mm_s = 60.0;
  EXPECT_EQ(clusterPoints(rigid_p, rigid_v, o).size(), 1u);
  EXPECT_GE(clusterPoints(arm_p, arm_v, o).size(), 2u);
  o.split_velocity_difference_mm_s = 0.0;  // the default: every long piece is halved
  EXPECT_EQ(clusterPoints(rigid_p, rigid_v, o).size(), 2u);
}

TEST(Clustering, FewPointsAreNoObject) {
  std::mt19937 rng(4);
  std::vector<Eigen::Vector3f> p, v;
  addBlob({0, 0, 2500}, {200, 0, 0}, 16, 16, &p, &v, rng);  // 25 points
  EXPECT_TRUE(clusterPoints(p, v, ClusteringOptions{}).empty());
  EXPECT_TRUE(clusterPoints({}, {}, ClusteringOptions{}).empty());
}

}  // namespace
}  // namespace triact
