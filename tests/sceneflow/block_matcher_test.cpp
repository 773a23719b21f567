#include "core/sceneflow/block_matcher.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace triact {
namespace {

// A textured image and its copy shifted left by `shift` px (a fronto-parallel plane).
void shiftedPair(double shift, cv::Mat* left, cv::Mat* right, unsigned seed = 3) {
  cv::Mat noise(240, 360, CV_8UC1);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
  cv::GaussianBlur(noise, noise, cv::Size(0, 0), 1.2);
  cv::Mat big;
  cv::resize(noise, big, cv::Size(), 1.0, 1.0);
  const cv::Mat M = (cv::Mat_<double>(2, 3) << 1, 0, shift, 0, 1, 0);  // right(x) = left(x + shift)
  *left = big;
  cv::warpAffine(big, *right, M, big.size(), cv::INTER_CUBIC | cv::WARP_INVERSE_MAP, cv::BORDER_REFLECT);
}

TEST(BlockMatcher, RecoversTheDisparityOfAPlaneWithSubpixelAccuracy) {
  for (double shift : {12.0, 20.25, 33.5}) {
    cv::Mat left, right;
    shiftedPair(shift, &left, &right);
    BlockMatcherOptions o;
    o.num_disparities = 48;
    const cv::Mat d = matchRectifiedPair(left, right, o);
    int kept = 0, total = 0;
    double err = 0.0;
    for (int y = 10; y < d.rows - 10; ++y)
      for (int x = 60; x < d.cols - 10; ++x) {
        ++total;
        if (std::isnan(d.at<float>(y, x))) continue;
        ++kept;
        err += std::abs(d.at<float>(y, x) - shift);
      }
    EXPECT_GT(kept, 0.9 * total) << shift;
    EXPECT_LT(err / kept, 0.15) << shift;  // subpixel: well under a pixel
  }
}

TEST(BlockMatcher, UntexturedAndOccludedPixelsAreLeftOut) {
  cv::Mat left(120, 200, CV_8UC1, cv::Scalar(100)), right = left.clone();
  cv::RNG rng(1);
  cv::Mat noise(left.size(), CV_8UC1);
  rng.fill(noise, cv::RNG::NORMAL, 0, 0.8);  // only sensor noise: no texture to match
  left += noise;
  BlockMatcherOptions o;
  o.num_disparities = 32;
  const cv::Mat d = matchRectifiedPair(left, right, o);
  EXPECT_LT(cv::countNonZero(d == d), 0.02 * d.total());
}

TEST(BlockMatcher, RejectsBadOptionsAndInputs) {
  BlockMatcherOptions o;
  o.num_disparities = 1;
  EXPECT_ANY_THROW(o.check());
  o = BlockMatcherOptions{};
  cv::Mat a(10, 10, CV_8UC1), b(10, 11, CV_8UC1);
  EXPECT_ANY_THROW(matchRectifiedPair(a, b, o));
}

TEST(BlockMatcher, CensusCodesCompareNeighboursWithTheCentre) {
  cv::Mat im(5, 5, CV_8UC1, cv::Scalar(10));
  im.at<uint8_t>(1, 1) = 0;  // top-left neighbour of the centre (2, 2) is darker
  const cv::Mat codes = censusTransform(im, 1);
  const uint64_t c = reinterpret_cast<const uint64_t*>(codes.ptr<double>(2))[2];
  EXPECT_EQ(c, uint64_t(1) << 7);  // the first of 8 bits, written first
}

// Middlebury's Aloe (full size, from Debian's opencv-doc): bad pixels (> 2 px) and density
// of our matcher against OpenCV's StereoBM and SGBM on the same pair.
TEST(BlockMatcher, MiddleburyAloeFewerBadPixelsThanSgbmAtSeventyPercentDensity) {
  const std::string dir = "/usr/share/doc/opencv-doc/examples/data/";
  if (!std::filesystem::exists(dir + "aloeL.jpg")) GTEST_SKIP() << "opencv-doc is not installed";
  const cv::Mat L = cv::imread(dir + "aloeL.jpg", cv::IMREAD_GRAYSCALE);
  const cv::Mat R = cv::imread(dir + "aloeR.jpg", cv::IMREAD_GRAYSCALE);
  const cv::Mat G = cv::imread(dir + "aloeGT.png", cv::IMREAD_GRAYSCALE);  // disparity px, 0 = unknown
  auto score = [&](const cv::Mat& d, double* density, double* bad) {
    int valid = 0, kept = 0, wrong = 0;
    for (int y = 0; y < G.rows; ++y)
      for (int x = 0; x < G.cols; ++x) {
        const int g = G.at<uint8_t>(y, x);
        if (g == 0) continue;
        ++valid;
        const float v = d.at<float>(y, x);
        if (!std::isfinite(v)) continue;
        ++kept;
        wrong += std::abs(v - g) > 2.0f;
      }
    *density = 100.0 * kept / valid;
    *bad = 100.0 * wrong / kept;
  };
  BlockMatcherOptions o;
  o.num_disparities = 256;
  double ours_density, ours_bad;
  score(matchRectifiedPair(L, R, o), &ours_density, &ours_bad);

  auto fromFixed = [](const cv::Mat& d16) {
    cv::Mat f;
    d16.convertTo(f, CV_32F, 1.0 / 16.0);
    f.setTo(std::numeric_limits<float>::quiet_NaN(), d16 < 0);
    return f;
  };
  cv::Mat bm16, sgbm16;
  cv::StereoBM::create(256, 15)->compute(L, R, bm16);
  // SGBM as OpenCV's stereo_match sample sets it up (block 5, 3-way).
  cv::StereoSGBM::create(0, 256, 5, 8 * 25, 32 * 25, 1, 0, 10, 100, 2, cv::StereoSGBM::MODE_SGBM_3WAY)
      ->compute(L, R, sgbm16);
  double bm_density, bm_bad, sgbm_density, sgbm_bad;
  score(fromFixed(bm16), &bm_density, &bm_bad);
  score(fromFixed(sgbm16), &sgbm_density, &sgbm_bad);
  std::printf("Aloe, bad pixels > 2 px of those kept / density:\n  ours %.2f%% / %.1f%%\n  StereoBM %.2f%% / %.1f%%\n"
              "  SGBM %.2f%% / %.1f%%\n",
              ours_bad, ours_density, bm_bad, bm_density, sgbm_bad, sgbm_density);
  EXPECT_GE(ours_density, 70.0);
  EXPECT_LT(ours_bad, sgbm_bad);
}

}  // namespace
}  // namespace triact
