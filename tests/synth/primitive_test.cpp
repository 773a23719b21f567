#include "core/synth/primitive.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

namespace triact::synth {
namespace {

bool hit(const Primitive& p, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double* t, Eigen::Vector3d* n) {
  const Eigen::Matrix3d Rt = p.rotation.transpose();
  if (!p.intersect(Rt * (o - p.center), Rt * d, 1e-6, t, n)) return false;
  *n = p.rotation * *n;
  return true;
}

TEST(Primitive, EllipsoidHitAndNormal) {
  Primitive p;
  p.shape = Shape::kEllipsoid;
  p.center = {0, 0, 1000};
  p.size = {100, 50, 20};
  double t;
  Eigen::Vector3d n;
  ASSERT_TRUE(hit(p, {0, 0, 0}, {0, 0, 1}, &t, &n));
  EXPECT_NEAR(t, 980.0, 1e-9);
  EXPECT_NEAR(n.z(), -1.0, 1e-12);
  EXPECT_FALSE(hit(p, {0, 60, 0}, {0, 0, 1}, &t, &n));
  ASSERT_TRUE(hit(p, {-500, 0, 1000}, {1, 0, 0}, &t, &n));
  EXPECT_NEAR(t, 400.0, 1e-9);
}

TEST(Primitive, RotatedBoxHitsItsNearFace) {
  Primitive p;
  p.shape = Shape::kBox;
  p.center = {0, 0, 1000};
  p.size = {100, 10, 10};
  p.rotation = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();  // long along y now
  double t;
  Eigen::Vector3d n;
  ASSERT_TRUE(hit(p, {0, 90, 0}, {0, 0, 1}, &t, &n));
  EXPECT_NEAR(t, 990.0, 1e-9);
  EXPECT_NEAR(n.z(), -1.0, 1e-12);
  EXPECT_FALSE(hit(p, {90, 0, 0}, {0, 0, 1}, &t, &n));
}

TEST(Primitive, CylinderSideAndCap) {
  const Primitive p = limbBetween(Shape::kCylinder, {0, -100, 1000}, {0, 100, 1000}, 30, Material{}, 3);
  double t;
  Eigen::Vector3d n;
  ASSERT_TRUE(hit(p, {0, 0, 0}, {0, 0, 1}, &t, &n));  // side, axis along y
  EXPECT_NEAR(t, 970.0, 1e-9);
  ASSERT_TRUE(hit(p, {0, -500, 1000}, {0, 1, 0}, &t, &n));  // cap
  EXPECT_NEAR(t, 400.0, 1e-9);
  EXPECT_NEAR(n.y(), -1.0, 1e-12);
  EXPECT_FALSE(hit(p, {0, 150, 0}, {0, 0, 1}, &t, &n));
  EXPECT_EQ(p.object_id, 3);
}

TEST(Primitive, RectangleIsSeenFromBothSides) {
  Primitive p;
  p.shape = Shape::kRectangle;
  p.center = {0, 0, 500};
  p.size = {50, 50, 0};
  double t;
  Eigen::Vector3d n;
  ASSERT_TRUE(hit(p, {10, 10, 0}, {0, 0, 1}, &t, &n));
  EXPECT_NEAR(t, 500.0, 1e-9);
  EXPECT_NEAR(n.z(), -1.0, 1e-12);  // the normal faces the ray
  ASSERT_TRUE(hit(p, {10, 10, 900}, {0, 0, -1}, &t, &n));
  EXPECT_NEAR(t, 400.0, 1e-9);
  EXPECT_NEAR(n.z(), 1.0, 1e-12);
  EXPECT_FALSE(hit(p, {60, 0, 0}, {0, 0, 1}, &t, &n));
}

TEST(Primitive, BoundingCornersEncloseTheShape) {
  const Primitive p = limbBetween(Shape::kEllipsoid, {0, 0, 0}, {100, 100, 100}, 20, Material{}, 1, 10);
  Eigen::Vector3d c[8];
  p.boundingCorners(c);
  Eigen::Vector3d lo = c[0], hi = c[0];
  for (auto& x : c) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
  EXPECT_TRUE((lo.array() <= -5.0).all());
  EXPECT_TRUE((hi.array() >= 105.0).all());
}

}  // namespace
}  // namespace triact::synth
