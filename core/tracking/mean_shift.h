#pragma once
// The two mean-shift stages of the 3D tracker (paper Sec. 3).
// Image-based (first stage): a grid on the plane parallel to cam0's image plane through the
// last centre, each grid point weighted by the target model's probability of its grey value
// (the mean over its projections into the three images); mean shift with an ellipse kernel
// moves the lateral centre; the orientation theta comes from the second moments of the
// probability mass, as in CamShift. It needs no 3D points.
// Point-cloud (second stage, eq. (1)): c_{j+1} = sum_n s_n g(s_n, c_j) q(iBin(s_n)) /
// sum_n g(s_n, c_j) q(iBin(s_n)) over the moving 3D points, with a truncated Gaussian kernel
// g; it moves the centre in depth too.

#include <Eigen/Core>
#include <array>
#include <opencv2/core.hpp>
#include <vector>

#include "core/geometry/ellipsoid.h"
#include "core/geometry/rig.h"
#include "core/tracking/target_model.h"

namespace triact {

struct MeanShiftOptions {
  double search_scale = 1.6;    // image stage: grid over +-search_scale semi-axes around the centre
  double grid_pixels = 2.0;     // image stage: grid spacing in pixels at the object's depth
  int max_iterations = 12;      // both stages
  double epsilon_mm = 0.5;      // both stages: stop when the centre moves less
  double kernel_sigma = 0.6;    // point-cloud stage: Gaussian sigma in units of the mean lateral axis
  double kernel_truncation = 2.0;  // point-cloud stage: g = 0 beyond this many sigmas
  bool update_orientation = true;  // image stage: theta from the second moments
  bool ratio_weights = true;       // image stage: q(bin) divided by the bin's share of the search region
  void check() const;
};

struct MeanShiftResult {
  Ellipsoid ellipsoid;
  int iterations = 0;
  double weight = 0.0;  // total probability mass under the kernel (0: nothing like the model)
};

// First stage: shifts the ellipsoid laterally (and turns it) in the frame's images.
MeanShiftResult imageMeanShift(const Ellipsoid& start, const TargetModel& model, const std::array<cv::Mat, 3>& images,
                               const Rig& rig, const MeanShiftOptions& options);

// Second stage over 3D points (world, mm) with their grey values; starts at `start`.
MeanShiftResult pointCloudMeanShift(const Ellipsoid& start, const TargetModel& model,
                                    const std::vector<Eigen::Vector3f>& points, const std::vector<float>& greys,
                                    const MeanShiftOptions& options);

}  // namespace triact
