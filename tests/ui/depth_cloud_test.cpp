#include "ui/depth_cloud.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "core/util/error.h"
#include "tests/support/expect_error.h"

namespace triact {
namespace {

// A camera with distortion and a pose that is not the identity, so that back-projection
// through the cached rays is checked where it is not trivial.
Camera testCamera() {
  Camera cam;
  cam.width = 64;
  cam.height = 48;
  cam.K << 70.0, 0.0, 31.0, 0.0, 72.0, 24.5, 0.0, 0.0, 1.0;
  cam.dist << -0.2, 0.05, 0.001, -0.002, 0.0;
  cam.R = Eigen::AngleAxisd(0.3, Eigen::Vector3d(0.2, 1.0, -0.4).normalized()).toRotationMatrix();
  cam.t = Eigen::Vector3d(120.0, -40.0, 300.0);
  return cam;
}

cv::Mat randomDepth(const Camera& cam, unsigned seed) {
  cv::Mat depth(cam.height, cam.width, CV_16UC1);
  cv::RNG rng(seed);
  rng.fill(depth, cv::RNG::UNIFORM, 500, 4000);
  for (int i = 0; i < 300; ++i) depth.at<uint16_t>(rng.uniform(0, cam.height), rng.uniform(0, cam.width)) = 0;
  return depth;
}

TEST(DepthCloudTest, EveryValidPixelIsBackProjectedIntoTheWorld) {
  const Camera cam = testCamera();
  const cv::Mat depth = randomDepth(cam, 11);
  const DepthCloud cloud = DepthCloudBuilder(cam, {1}).build(depth);
  ASSERT_EQ(cloud.size(), static_cast<size_t>(cv::countNonZero(depth)));
  ASSERT_EQ(cloud.depths.size(), cloud.size());
  size_t i = 0;
  double lo = 1e9, hi = 0.0;
  for (int v = 0; v < depth.rows; ++v) {
    for (int u = 0; u < depth.cols; ++u) {
      const double z = depth.at<uint16_t>(v, u);
      if (z == 0.0) continue;
      const Eigen::Vector3d expected = cam.backProject(Eigen::Vector2d(u, v), z);
      ASSERT_LT((cloud.points[i].cast<double>() - expected).norm(), 2e-3) << "pixel " << u << "," << v;
      EXPECT_FLOAT_EQ(cloud.depths[i], static_cast<float>(z));
      EXPECT_NEAR(cam.depth(cloud.points[i].cast<double>()), z, 2e-3);
      lo = std::min(lo, z);
      hi = std::max(hi, z);
      ++i;
    }
  }
  EXPECT_FLOAT_EQ(cloud.min_depth, static_cast<float>(lo));
  EXPECT_FLOAT_EQ(cloud.max_depth, static_cast<float>(hi));
}

TEST(DepthCloudTest, StrideTakesEveryNthPixelInBothDirections) {
  const Camera cam = testCamera();
  const cv::Mat depth = randomDepth(cam, 12);
  for (int stride : {2, 3, 5}) {
    size_t expected = 0;
    for (int v = 0; v < depth.rows; v += stride)
      for (int u = 0; u < depth.cols; u += stride) expected += depth.at<uint16_t>(v, u) != 0;
    const DepthCloud cloud = DepthCloudBuilder(cam, {stride}).build(depth);
    EXPECT_EQ(cloud.size(), expected) << "stride " << stride;
    // The first valid sampled pixel comes first.
    int u0 = -1, v0 = -1;
    for (int v = 0; v < depth.rows && u0 < 0; v += stride)
      for (int u = 0; u < depth.cols && u0 < 0; u += stride)
        if (depth.at<uint16_t>(v, u) != 0) u0 = u, v0 = v;
    const Eigen::Vector3d first = cam.backProject(Eigen::Vector2d(u0, v0), depth.at<uint16_t>(v0, u0));
    EXPECT_LT((cloud.points.front().cast<double>() - first).norm(), 2e-3);
  }
}

TEST(DepthCloudTest, DepthLimitsLeaveOutNearAndFarPixels) {
  const Camera cam = testCamera();
  const cv::Mat depth = randomDepth(cam, 13);
  DepthCloudOptions options;
  options.stride = 1;
  options.min_depth_mm = 1000.0;
  options.max_depth_mm = 3000.0;
  const DepthCloud cloud = DepthCloudBuilder(cam, options).build(depth);
  EXPECT_EQ(cloud.size(), static_cast<size_t>(cv::countNonZero((depth >= 1000) & (depth <= 3000))));
  EXPECT_GE(cloud.min_depth, 1000.0f);
  EXPECT_LE(cloud.max_depth, 3000.0f);
}

TEST(DepthCloudTest, AMapWithoutValidDepthGivesAnEmptyCloud) {
  const Camera cam = testCamera();
  const DepthCloud cloud = DepthCloudBuilder(cam, {}).build(cv::Mat::zeros(cam.height, cam.width, CV_16UC1));
  EXPECT_TRUE(cloud.empty());
  EXPECT_EQ(cloud.min_depth, 0.0f);
}

TEST(DepthCloudTest, BadOptionsAndMapsAreErrors) {
  const Camera cam = testCamera();
  EXPECT_ERROR_WITH(DepthCloudBuilder(cam, {0}), "stride");
  DepthCloudOptions swapped;
  swapped.min_depth_mm = 3000.0;
  swapped.max_depth_mm = 1000.0;
  EXPECT_ERROR_WITH(swapped.check(), "min_depth_mm", "max_depth_mm");
  const DepthCloudBuilder builder(cam, {});
  EXPECT_ERROR_WITH(builder.build(cv::Mat::zeros(cam.height, cam.width, CV_32FC1)), "16-bit");
  EXPECT_ERROR_WITH(builder.build(cv::Mat::zeros(10, 20, CV_16UC1)), "20x10", "64x48");
}

}  // namespace
}  // namespace triact
