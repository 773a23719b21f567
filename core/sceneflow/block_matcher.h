#pragma once
// The project's pair matcher: sparse correlation stereo on a rectified pair (method.md,
// stage 1). Matching cost: Hamming distance of census transforms (robust to the gain and
// offset differences between cameras), aggregated over a square window; winner takes all;
// then only confident pixels are kept: a left-right consistency check, a uniqueness test
// against the second-best disparity, and a texture test on the cost curve. Subpixel
// disparity from a parabola through the costs around the minimum.

#include <opencv2/core.hpp>

namespace triact {

struct BlockMatcherOptions {
  int min_disparity = 0;          // smallest disparity searched, px
  int num_disparities = 64;       // disparities searched: [min, min + num)
  int census_radius = 3;          // census window (2r+1)^2 - 1 bits, r <= 3
  int window_radius = 4;          // aggregation window (2r+1)^2
  double uniqueness = 0.08;       // best cost must be this fraction below the second best (beyond +-1 px)
  double min_texture = 0.12;      // (mean - best) / mean cost of a pixel's cost curve must reach this
  double lr_tolerance = 1.0;      // max |d_left - d_right| of the consistency check, px
  bool subpixel = true;           // parabola fit of the disparity
  int threads = 0;                // row bands matched in parallel; 0 = OpenCV's thread count

  void check() const;  // throws triact::Error naming the option
};

// Disparity of every pixel of the left image (CV_32F, px); NaN where no confident match.
// Both images 8-bit grey of the same size; the match of left pixel x is right pixel x - d.
cv::Mat matchRectifiedPair(const cv::Mat& left, const cv::Mat& right, const BlockMatcherOptions& options);

// Census transform: per pixel, one bit per neighbour in a (2r+1)^2 window (1 when darker
// than the centre). Borders replicate the edge pixels. CV_64F storage of uint64 codes.
cv::Mat censusTransform(const cv::Mat& image, int radius);

}  // namespace triact
