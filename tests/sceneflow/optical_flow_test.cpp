#include "core/sceneflow/optical_flow.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

namespace triact {
namespace {

cv::Mat texture(unsigned seed) {
  cv::Mat noise(240, 320, CV_8UC1);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
  cv::GaussianBlur(noise, noise, cv::Size(0, 0), 2.0);
  cv::normalize(noise, noise, 0, 255, cv::NORM_MINMAX);
  return noise;
}

TEST(OpticalFlow, KnownShiftIsRecovered) {
  const cv::Mat a = texture(4);
  cv::Mat b;
  const double sx = 2.5, sy = -1.25;
  const cv::Mat M = (cv::Mat_<double>(2, 3) << 1, 0, sx, 0, 1, sy);  // b(x) = a(x - s): content moves by s
  cv::warpAffine(a, b, M, a.size(), cv::INTER_CUBIC, cv::BORDER_REFLECT);
  for (FlowMethod method : {FlowMethod::kDis, FlowMethod::kTvl1}) {
    OpticalFlowOptions o;
    o.method = method;
    OpticalFlow flow(o);
    const cv::Mat f = flow.compute(a, b);
    const cv::Scalar mean = cv::mean(f(cv::Rect(40, 40, 240, 160)));
    EXPECT_NEAR(mean[0], sx, 0.15) << flowMethodName(method);
    EXPECT_NEAR(mean[1], sy, 0.15) << flowMethodName(method);
  }
}

// A small object moving fast over a still background, as a hand on the benchmark's scenes:
// DIS from pyramid level 1 (dis_finest_scale) follows it, from the preset's level 2 it lags
// (flow from the later frame back, at the object, as stage 1 computes it).
TEST(OpticalFlow, AFinerLevelFollowsASmallFastObject) {
  const cv::Mat background = texture(8), object = texture(9)(cv::Rect(100, 60, 36, 36));
  cv::Mat a = background.clone(), b = background.clone();
  const int shift = 10;  // px per frame
  object.copyTo(a(cv::Rect(120, 80, 36, 36)));
  object.copyTo(b(cv::Rect(120 + shift, 80, 36, 36)));
  auto motionOfObject = [&](int finest_scale) {
    OpticalFlowOptions o;
    o.dis_finest_scale = finest_scale;
    OpticalFlow flow(o);
    return -cv::mean(flow.compute(b, a)(cv::Rect(120 + shift + 9, 89, 18, 18)))[0];
  };
  const double preset = motionOfObject(-1), finer = motionOfObject(1);
  EXPECT_NEAR(finer, shift, 1.0);
  EXPECT_LT(preset, shift - 3.0);  // 4 px measured
  OpticalFlowOptions bad;
  bad.dis_finest_scale = 7;
  EXPECT_ANY_THROW(bad.check());
}

TEST(OpticalFlow, MethodNames) {
  EXPECT_EQ(parseFlowMethod("tvl1"), FlowMethod::kTvl1);
  EXPECT_EQ(flowMethodName(parseFlowMethod("dis")), "dis");
  EXPECT_ANY_THROW(parseFlowMethod("farneback"));
  OpticalFlowOptions o;
  o.dis_preset = 5;
  EXPECT_ANY_THROW(o.check());
}

}  // namespace
}  // namespace triact
