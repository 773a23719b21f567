#include "core/geometry/camera.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <opencv2/calib3d.hpp>
#include <random>

namespace triact {
namespace {

Camera distortedCamera() {
  Camera cam;
  cam.K << 812.5, 0.0, 322.1, 0.0, 808.3, 241.7, 0.0, 0.0, 1.0;
  cam.dist << -0.21, 0.08, 0.0012, -0.0007, -0.015;
  cam.R = Eigen::AngleAxisd(0.05, Eigen::Vector3d(0.3, 1.0, 0.1).normalized()).toRotationMatrix();
  cam.t = Eigen::Vector3d(-150.0, 3.0, 1.5);
  return cam;
}

TEST(Camera, ProjectionAgreesWithOpenCvProjectPoints) {
  const Camera cam = distortedCamera();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> lateral(-900.0, 900.0), depth(1500.0, 4000.0);
  std::vector<cv::Point3d> points;
  for (int i = 0; i < 200; ++i) points.emplace_back(lateral(rng), lateral(rng) * 0.7, depth(rng));
  cv::Mat K(3, 3, CV_64F), dist(1, 5, CV_64F), R(3, 3, CV_64F), rvec, tvec(3, 1, CV_64F);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) K.at<double>(r, c) = cam.K(r, c), R.at<double>(r, c) = cam.R(r, c);
  for (int i = 0; i < 5; ++i) dist.at<double>(i) = cam.dist[i];
  for (int i = 0; i < 3; ++i) tvec.at<double>(i) = cam.t[i];
  cv::Rodrigues(R, rvec);
  std::vector<cv::Point2d> expected;
  cv::projectPoints(points, rvec, tvec, K, dist, expected);
  for (size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector2d p = cam.project(Eigen::Vector3d(points[i].x, points[i].y, points[i].z));
    EXPECT_NEAR(p.x(), expected[i].x, 1e-6);
    EXPECT_NEAR(p.y(), expected[i].y, 1e-6);
  }
}

TEST(Camera, BackProjectionInvertsProjection) {
  const Camera cam = distortedCamera();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 639.0), v(0.0, 479.0), z(800.0, 5000.0);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector2d pixel(u(rng), v(rng));
    const double depth = z(rng);
    const Eigen::Vector3d X = cam.backProject(pixel, depth);
    EXPECT_NEAR(cam.depth(X), depth, 1e-6);
    EXPECT_LT((cam.project(X) - pixel).norm(), 1e-6);
    // The ray direction points from the centre through the same world point.
    const Eigen::Vector3d dir = cam.rayDirection(pixel);
    EXPECT_LT((dir - (X - cam.center()).normalized()).norm(), 1e-9);
  }
}

TEST(Camera, UndistortInvertsDistort) {
  const Camera cam = distortedCamera();
  for (double x = -0.4; x <= 0.4; x += 0.05)
    for (double y = -0.3; y <= 0.3; y += 0.05) {
      const Eigen::Vector2d n(x, y);
      EXPECT_LT((cam.undistort(cam.distort(n)) - n).norm(), 1e-12);
    }
}

TEST(Camera, DistortJacobianMatchesFiniteDifferences) {
  const Camera cam = distortedCamera();
  const Eigen::Vector2d n(0.21, -0.17);
  const Eigen::Matrix2d J = cam.distortJacobian(n);
  const double h = 1e-7;
  for (int k = 0; k < 2; ++k) {
    Eigen::Vector2d d = Eigen::Vector2d::Zero();
    d[k] = h;
    const Eigen::Vector2d numeric = (cam.distort(n + d) - cam.distort(n - d)) / (2 * h);
    EXPECT_NEAR(J(0, k), numeric.x(), 1e-6);
    EXPECT_NEAR(J(1, k), numeric.y(), 1e-6);
  }
}

TEST(Camera, PixelFootprintIsDepthOverFocalLength) {
  Camera cam;
  cam.K << 800.0, 0.0, 319.5, 0.0, 800.0, 239.5, 0.0, 0.0, 1.0;
  EXPECT_DOUBLE_EQ(cam.pixelFootprint(3000.0), 3.75);
  // Two pixels one apart at that depth are one footprint apart in the world.
  const Eigen::Vector3d a = cam.backProject({100.0, 100.0}, 3000.0), b = cam.backProject({101.0, 100.0}, 3000.0);
  EXPECT_NEAR((a - b).norm(), 3.75, 1e-9);
}

TEST(Camera, CentreAndInImage) {
  const Camera cam = distortedCamera();
  EXPECT_LT(cam.toCamera(cam.center()).norm(), 1e-9);
  EXPECT_TRUE(cam.inImage({0.0, 0.0}));
  EXPECT_TRUE(cam.inImage({639.4, 479.4}));
  EXPECT_FALSE(cam.inImage({639.6, 10.0}));
  EXPECT_FALSE(cam.inImage({-0.6, 10.0}));
}

}  // namespace
}  // namespace triact
