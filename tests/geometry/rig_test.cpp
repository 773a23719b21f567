#include "core/geometry/rig.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

namespace triact {
namespace {

Rig lShapedRig() {
  Rig rig;
  for (auto& cam : rig.cameras) cam.K << 800.0, 0.0, 319.5, 0.0, 800.0, 239.5, 0.0, 0.0, 1.0;
  rig.cameras[1].t = Eigen::Vector3d(-150.0, 0.0, 0.0);  // 150 mm to the right
  rig.cameras[1].R = Eigen::AngleAxisd(0.004, Eigen::Vector3d::UnitY()).toRotationMatrix();
  rig.cameras[2].t = Eigen::Vector3d(0.0, -150.0, 0.0);  // 150 mm below
  rig.cameras[2].dist << -0.05, 0.01, 0.0, 0.0, 0.0;
  return rig;
}

TEST(Rig, Baselines) {
  Rig rig = lShapedRig();
  rig.cameras[1].R.setIdentity();
  EXPECT_NEAR(rig.baseline(0, 1), 150.0, 1e-9);
  EXPECT_NEAR(rig.baseline(0, 2), 150.0, 1e-9);
  EXPECT_NEAR(rig.baseline(1, 2), 150.0 * std::sqrt(2.0), 1e-9);
}

TEST(Rig, TriangulationRecoversThePointFromExactPixels) {
  const Rig rig = lShapedRig();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> lat(-600.0, 600.0), z(2200.0, 3300.0);
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector3d X(lat(rng), lat(rng) * 0.6, z(rng));
    std::vector<PixelObservation> obs;
    for (int c = 0; c < 3; ++c) obs.push_back({c, rig.cam(c).project(X)});
    const auto t = triangulate(rig, obs);
    ASSERT_TRUE(t.has_value());
    EXPECT_LT((t->point - X).norm(), 1e-6);
    EXPECT_LT(t->rms_reprojection_error, 1e-6);
  }
}

TEST(Rig, TriangulationErrorGrowsAlongDepthWithPixelNoise) {
  // Small baseline: a pixel of disparity at 3 m is many centimetres of depth, not of x/y.
  const Rig rig = lShapedRig();
  const Eigen::Vector3d X(100.0, -50.0, 3000.0);
  std::vector<PixelObservation> obs{{0, rig.cam(0).project(X)}, {1, rig.cam(1).project(X) + Eigen::Vector2d(0.5, 0.0)}};
  const auto t = triangulate(rig, obs);
  ASSERT_TRUE(t.has_value());
  const Eigen::Vector3d err = t->point - X;
  EXPECT_GT(std::abs(err.z()), 20.0);  // 3000^2 / (800 * 150) * 0.5 px ~ 37 mm
  EXPECT_LT(std::abs(err.z()), 60.0);
  EXPECT_LT(std::abs(err.y()), 1.0);
}

TEST(Rig, TriangulationNeedsTwoViews) {
  const Rig rig = lShapedRig();
  EXPECT_FALSE(triangulate(rig, {{0, {320.0, 240.0}}}).has_value());
}

}  // namespace
}  // namespace triact
