#include "core/geometry/ellipsoid.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

namespace triact {
namespace {

Camera pinhole() {
  Camera cam;
  cam.K << 800.0, 0.0, 319.5, 0.0, 800.0, 239.5, 0.0, 0.0, 1.0;
  return cam;
}

TEST(Ellipsoid, SphereOnAxisProjectsToTheExactCircle) {
  const Camera cam = pinhole();
  Ellipsoid e;
  e.center = Eigen::Vector3d(0.0, 0.0, 2000.0);
  e.axes = Eigen::Vector3d::Constant(100.0);
  ImageEllipse img;
  ASSERT_TRUE(projectEllipsoid(e, cam, &img));
  // The silhouette cone's half angle: sin(a) = r / d, so the image radius is f * tan(a).
  const double radius = 800.0 * std::tan(std::asin(100.0 / 2000.0));
  EXPECT_NEAR(img.center.x(), 319.5, 1e-9);
  EXPECT_NEAR(img.center.y(), 239.5, 1e-9);
  EXPECT_NEAR(img.major, radius, 1e-6);
  EXPECT_NEAR(img.minor, radius, 1e-6);
}

TEST(Ellipsoid, RotatedEllipsoidOutlineTouchesTheSilhouette) {
  // Every surface point projects inside the ellipse, and some touch its boundary.
  Camera cam = pinhole();
  cam.R = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  cam.t = Eigen::Vector3d(40.0, -20.0, 100.0);
  Ellipsoid e;
  e.center = Eigen::Vector3d(150.0, 80.0, 2600.0);
  e.axes = Eigen::Vector3d(140.0, 45.0, 60.0);
  e.theta = 0.7;
  ImageEllipse img;
  ASSERT_TRUE(projectEllipsoid(e, cam, &img));
  EXPECT_GE(img.major, img.minor);
  const Eigen::Matrix2d Sinv = img.shape().inverse();
  double max_m = 0.0;
  for (int i = 0; i < 180; ++i)
    for (int j = 0; j < 90; ++j) {
      const double u = 2 * M_PI * i / 180, v = M_PI * j / 89;
      const Eigen::Vector3d local(e.axes.x() * std::cos(u) * std::sin(v), e.axes.y() * std::sin(u) * std::sin(v),
                                  e.axes.z() * std::cos(v));
      const Eigen::Vector2d d = cam.project(e.center + e.orientation() * local) - img.center;
      max_m = std::max(max_m, d.dot(Sinv * d));
    }
  EXPECT_LE(max_m, 1.0 + 1e-6);
  EXPECT_GE(max_m, 0.995);
}

TEST(Ellipsoid, ThetaRotatesAboutTheDepthAxis) {
  Ellipsoid e;
  e.axes = Eigen::Vector3d(100.0, 20.0, 20.0);
  e.theta = M_PI / 2;
  const Eigen::Vector3d a_dir = e.orientation().col(0);
  EXPECT_NEAR(a_dir.y(), 1.0, 1e-12);
  EXPECT_TRUE(e.contains(Eigen::Vector3d(0.0, 90.0, 0.0)));
  EXPECT_FALSE(e.contains(Eigen::Vector3d(90.0, 0.0, 0.0)));
  ImageEllipse img;
  e.center = Eigen::Vector3d(0.0, 0.0, 2000.0);
  ASSERT_TRUE(projectEllipsoid(e, pinhole(), &img));
  EXPECT_NEAR(std::abs(std::sin(img.angle)), 1.0, 1e-9);  // major axis along v
}

TEST(Ellipsoid, BehindOrAcrossTheCameraIsNotProjected) {
  Ellipsoid e;
  e.axes = Eigen::Vector3d::Constant(100.0);
  ImageEllipse img;
  e.center = Eigen::Vector3d(0.0, 0.0, -2000.0);
  EXPECT_FALSE(projectEllipsoid(e, pinhole(), &img));
  e.center = Eigen::Vector3d(0.0, 0.0, 50.0);
  EXPECT_FALSE(projectEllipsoid(e, pinhole(), &img));
}

}  // namespace
}  // namespace triact
