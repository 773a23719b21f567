#include "tests/support/tiny_sequence.h"
#include "core/tracking/target_model.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

namespace triact {
namespace {

using test::idealRig;

TEST(TargetModel, HistogramOfAUniformSurfaceIsOneBin) {
  const Rig rig = idealRig();
  Ellipsoid e;
  e.center = Eigen::Vector3d(0, 0, 2500);
  e.axes = Eigen::Vector3d(80, 50, 40);
  const TargetModel m = TargetModel::fromEllipsoid(e, test::uniformImages(200), rig, TargetModelOptions{});
  ASSERT_EQ(m.bins(), 32);
  EXPECT_NEAR(m.histogram()[m.binOf(200)], 1.0, 1e-5);
  EXPECT_NEAR(m.probability(200), 1.0, 1e-5);
  EXPECT_EQ(m.probability(20), 0.0f);
  EXPECT_NEAR(m.similarity(m), 1.0, 1e-5);
}

TEST(TargetModel, HalfDarkHalfBrightSurfaceWeighsTheCentreMore) {
  // Left half of the image dark, right half bright; the ellipsoid straddles the edge a
  // little right of its centre, so more of its kernel-weighted surface is dark.
  const Rig rig = idealRig();
  std::array<cv::Mat, 3> images;
  for (int c = 0; c < 3; ++c) {
    images[c] = cv::Mat(480, 640, CV_8UC1, cv::Scalar(40));
    const Eigen::Vector2d edge = rig.cam(c).project(Eigen::Vector3d(30, 0, 2500));
    cv::rectangle(images[c], cv::Point(cvRound(edge.x()), 0), cv::Point(639, 479), cv::Scalar(220), cv::FILLED);
  }
  Ellipsoid e;
  e.center = Eigen::Vector3d(0, 0, 2500);
  e.axes = Eigen::Vector3d(100, 100, 60);
  const TargetModel m = TargetModel::fromEllipsoid(e, images, rig, TargetModelOptions{});
  const double dark = m.probability(40), bright = m.probability(220);
  EXPECT_GT(dark, bright);
  EXPECT_GT(bright, 0.1);
  EXPECT_NEAR(dark + bright, 1.0, 0.05);  // a little mass in between, from the bilinear edge
}

TEST(TargetModel, UpdateBlendsAndKeepsTheModelWhenNothingIsSeen) {
  TargetModel a(4), b(4);
  const Rig rig = idealRig();
  Ellipsoid e;
  e.center = Eigen::Vector3d(0, 0, 2500);
  a = TargetModel::fromEllipsoid(e, test::uniformImages(10), rig, TargetModelOptions{});
  b = TargetModel::fromEllipsoid(e, test::uniformImages(250), rig, TargetModelOptions{});
  TargetModel c = a;
  c.update(b, 0.25);
  EXPECT_NEAR(c.probability(10), 0.75, 1e-5);
  EXPECT_NEAR(c.probability(250), 0.25, 1e-5);
  c.update(TargetModel(32), 0.5);  // an empty observation changes nothing
  EXPECT_NEAR(c.probability(10), 0.75, 1e-5);
}

}  // namespace
}  // namespace triact
