#include "tests/support/tiny_sequence.h"
#include "core/tracking/mean_shift.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>

namespace triact {
namespace {

using test::idealRig;

// A bright elliptical target at `centre` on a dark, noisy background, in all three cameras.
std::array<cv::Mat, 3> target(const Rig& rig, const Eigen::Vector3d& centre, double theta) {
  std::array<cv::Mat, 3> images;
  cv::RNG rng(3);
  for (int c = 0; c < 3; ++c) {
    images[c] = cv::Mat(480, 640, CV_8UC1);
    rng.fill(images[c], cv::RNG::UNIFORM, 20, 90);
    const Eigen::Vector2d p = rig.cam(c).project(centre);
    const double scale = 800.0 / rig.cam(c).depth(centre);
    cv::ellipse(images[c], cv::Point(cvRound(p.x()), cvRound(p.y())), cv::Size(cvRound(90 * scale), cvRound(40 * scale)),
                theta * 180.0 / M_PI, 0, 360, cv::Scalar(210), cv::FILLED);
  }
  return images;
}

TEST(ImageMeanShift, ConvergesOnTheTargetFromAnOffsetStart) {
  const Rig rig = idealRig();
  const Eigen::Vector3d truth(60, -40, 2600);
  const auto images = target(rig, truth, 0.5);
  Ellipsoid start;
  start.center = truth + Eigen::Vector3d(45, -30, 0);
  start.axes = Eigen::Vector3d(90, 40, 40);
  start.theta = 0.0;
  // The model of the target where it is.
  Ellipsoid at_truth = start;
  at_truth.center = truth;
  at_truth.theta = 0.5;
  const TargetModel model = TargetModel::fromEllipsoid(at_truth, images, rig, TargetModelOptions{});
  const MeanShiftResult r = imageMeanShift(start, model, images, rig, MeanShiftOptions{});
  EXPECT_LT((r.ellipsoid.center - truth).head<2>().norm(), 8.0);
  EXPECT_EQ(r.ellipsoid.center.z(), start.center.z());  // the image stage moves laterally only
  EXPECT_NEAR(r.ellipsoid.theta, 0.5, 0.12);            // CamShift orientation
  EXPECT_GT(r.iterations, 1);
}

TEST(PointCloudMeanShift, ConvergesInDepthToo) {
  std::mt19937 rng(7);
  std::normal_distribution<float> n(0.f, 20.f);
  const Eigen::Vector3f truth(100, 50, 2700);
  std::vector<Eigen::Vector3f> points;
  std::vector<float> greys;
  for (int i = 0; i < 500; ++i) {
    points.push_back(truth + Eigen::Vector3f(n(rng), n(rng), n(rng)));
    greys.push_back(200.f);  // the target's grey
  }
  for (int i = 0; i < 500; ++i) {
    points.push_back(truth + Eigen::Vector3f(60 + n(rng), n(rng), 40 + n(rng)));  // another object nearby
    greys.push_back(50.f);
  }
  TargetModel model(32);
  {
    const Rig rig = idealRig();
    Ellipsoid e;
    e.center = Eigen::Vector3d(0, 0, 2500);
    const std::array<cv::Mat, 3> bright{cv::Mat(480, 640, CV_8UC1, cv::Scalar(200)),
                                        cv::Mat(480, 640, CV_8UC1, cv::Scalar(200)),
                                        cv::Mat(480, 640, CV_8UC1, cv::Scalar(200))};
    model = TargetModel::fromEllipsoid(e, bright, rig, TargetModelOptions{});
  }
  Ellipsoid start;
  start.center = (truth + Eigen::Vector3f(-30, 25, 90)).cast<double>();
  start.axes = Eigen::Vector3d(70, 70, 50);
  const MeanShiftResult r = pointCloudMeanShift(start, model, points, greys, MeanShiftOptions{});
  EXPECT_LT((r.ellipsoid.center - truth.cast<double>()).norm(), 6.0);  // the other grey does not pull
  EXPECT_GT(r.weight, 0.0);
  const MeanShiftResult none = pointCloudMeanShift(start, model, {}, {}, MeanShiftOptions{});
  EXPECT_EQ(none.ellipsoid.center, start.center);
}

}  // namespace
}  // namespace triact
