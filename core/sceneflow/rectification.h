#pragma once
// Rectification of one camera pair of the rig (method.md, stage 1: cv::stereoRectify), for
// any rig the format allows: lens distortion, mis-aligned cameras, a horizontal or a
// vertical or a diagonal baseline, the partner on either side of the reference. The matcher
// always sees a left/right pair with horizontal epipolar lines and positive disparities: a
// vertical pair is transposed (rows become columns), and a pair whose partner lies left of
// (or above) the reference is mirrored (columns reversed).

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "core/geometry/rig.h"

namespace triact {

class RectifiedPair {
 public:
  // Pair of reference camera `a` (cam0) and partner `b` (cam1 or cam2) of `rig`.
  RectifiedPair(const Rig& rig, int a, int b);

  bool vertical() const { return vertical_; }
  // The partner lies left of (vertical: above) the reference in the rectified images.
  bool mirrored() const { return mirrored_; }
  int reference() const { return a_; }
  int partner() const { return b_; }
  // Size of the matcher's images (transposed for a vertical pair).
  cv::Size matchSize() const { return vertical_ ? cv::Size(size_.height, size_.width) : size_; }
  double focal() const { return f_; }          // px, of the rectified images
  double baseline() const { return baseline_; }  // mm
  // Disparity (px) of a point at depth z (mm) along the rectified optical axis.
  double disparityAtDepth(double z) const { return f_ * baseline_ / z; }

  // Rectifies the pair's original images into the matcher's left (a) and right (b).
  void rectify(const cv::Mat& image_a, const cv::Mat& image_b, cv::Mat* left, cv::Mat* right) const;
  // The point in world coordinates seen at matcher pixel (u, v) with disparity d > 0.
  Eigen::Vector3d toWorld(double u, double v, double d) const;
  // The matcher pixel and disparity of a world point (inverse of toWorld).
  Eigen::Vector3d toMatcher(const Eigen::Vector3d& world) const;

 private:
  int a_, b_;
  bool vertical_ = false;
  bool mirrored_ = false;
  cv::Size size_;
  cv::Mat map_a1_, map_a2_, map_b1_, map_b2_;
  double f_ = 0.0, cx_ = 0.0, cy_ = 0.0, baseline_ = 0.0;
  Eigen::Matrix3d rect_from_a_ = Eigen::Matrix3d::Identity();  // rotation camera a -> rectified a
  Camera cam_a_;
};

}  // namespace triact
