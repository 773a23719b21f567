#pragma once
// Trinocular sparse stereo (method.md, stage 1, step 1): the horizontal pair (cam0-cam1) and
// the vertical pair (cam0-cam2) are rectified and matched on their own, then fused on cam0's
// pixel grid into one set of confident 3D points: kept where both pairs agree on the depth
// within a tolerance, or where one pair is confident and the other has no answer.

#include <Eigen/Core>
#include <array>
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "core/geometry/rig.h"
#include "core/sceneflow/block_matcher.h"
#include "core/sceneflow/rectification.h"

namespace triact {

struct StereoOptions {
  // Its disparity range is set from the depth range below. At the matching resolution a
  // 7x7 window and a stricter uniqueness keep fewer points at occlusions, where one pair's
  // windows straddle a depth edge (measured on the generator's scenes).
  BlockMatcherOptions matcher = [] {
    BlockMatcherOptions m;
    m.window_radius = 3;
    m.uniqueness = 0.15;
    return m;
  }();
  int downsample = 2;                // match at 1/downsample of the image size (1: full); the
                                     // paper's stereo is sparse, and 2 keeps the stage at 14 fps
  double min_depth_mm = 1200.0;      // nearest depth searched
  double max_depth_mm = 7000.0;      // farthest depth searched
  double fusion_tolerance_px = 1.5;  // the pairs agree when their disparities (full resolution) differ less
  bool keep_single_pair = true;      // keep a point that one pair matched and the other could not
  int speckle_size = 40;             // connected regions of at most this many matcher pixels whose
                                     // disparities differ from all around are removed (0: off)
  double speckle_range_px = 1.0;     // disparity step (matching resolution) that separates regions

  void check() const;  // throws triact::Error naming the option
};

// The cell of cam0's matching grid (1/downsample of the image size) that holds a cam0 pixel.
inline cv::Point matchingCell(const cv::Point2f& cam0_pixel, int downsample) {
  return cv::Point(cvRound((cam0_pixel.x + 0.5f) / downsample - 0.5f), cvRound((cam0_pixel.y + 0.5f) / downsample - 0.5f));
}

// One 3D point with the cam0 pixel where it is seen.
struct StereoPoint {
  Eigen::Vector3f world;  // mm
  cv::Point2f pixel;      // cam0 image, px
  float depth = 0.0f;     // z in cam0, mm
  uint8_t pairs = 0;      // bit 0: horizontal pair found it, bit 1: vertical pair
};

struct StereoResult {
  std::vector<StereoPoint> points;
  cv::Size grid;                      // cam0's pixel grid at the matching resolution
  std::array<cv::Mat, 2> disparity;   // matcher output of each pair (inspection), CV_32F
};

class TrinocularStereo {
 public:
  TrinocularStereo(const Rig& rig, const StereoOptions& options);

  // Matches both pairs of one frame triple (three 8-bit grey images of the rig's sizes).
  StereoResult compute(const std::array<cv::Mat, 3>& images) const;
  const StereoOptions& options() const { return options_; }

 private:
  struct Pair {
    std::unique_ptr<RectifiedPair> rect;
    BlockMatcherOptions matcher;
    cv::Mat cam0_pixel;  // CV_32FC2: cam0 pixel of each matcher pixel (independent of the depth)
    cv::Mat ray0;        // CV_32FC3: cam0-frame point of each matcher pixel at unit rectified depth
  };
  Rig rig_;
  StereoOptions options_;
  std::array<Pair, 2> pairs_;
};

}  // namespace triact
