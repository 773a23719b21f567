#pragma once
// The target model q(id) of a tracked object (paper Sec. 3): a 1D histogram of grey values
// sampled on the ellipsoid's surface. A grid at the pixel resolution of the current depth is
// laid on the half of the surface that faces cam0; each grid point is projected into all
// three images and binned by the mean of the three grey values (iBin); points are weighted by
// the Epanechnikov profile of their lateral distance from the centre; the histogram is
// normalised.

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <opencv2/core.hpp>
#include <vector>

#include "core/geometry/ellipsoid.h"
#include "core/geometry/rig.h"

namespace triact {

struct TargetModelOptions {
  int bins = 32;                 // histogram bins over 0-255
  double grid_pixels = 1.0;      // grid spacing on the surface, in pixels at the object's depth
  double update_rate = 0.2;      // q <- (1 - rate) q + rate q_observed, every time step
  void check() const;
};

// Mean grey value of a world point over the cameras that see it (bilinear); -1 when none.
float meanGrey(const Eigen::Vector3d& world, const std::array<cv::Mat, 3>& images, const Rig& rig);

class TargetModel {
 public:
  TargetModel() = default;
  explicit TargetModel(int bins) : q_(bins, 0.0f) {}

  // The histogram of `e`'s cam0-facing surface in the frame's images.
  static TargetModel fromEllipsoid(const Ellipsoid& e, const std::array<cv::Mat, 3>& images, const Rig& rig,
                                   const TargetModelOptions& options);

  int bins() const { return static_cast<int>(q_.size()); }
  // Bin of a grey value; interpolated greys are rounded first (199.99998 is 200).
  int binOf(float grey) const {
    return std::min(bins() - 1, std::max(0, static_cast<int>(std::floor(grey + 0.5f) * bins() / 256.0f)));
  }
  // q(iBin): the model's probability of a grey value.
  float probability(float grey) const { return grey < 0.0f ? 0.0f : q_[binOf(grey)]; }
  const std::vector<float>& histogram() const { return q_; }
  bool empty() const { return q_.empty(); }
  // Blends in an observed histogram (rate in [0, 1]).
  void update(const TargetModel& observed, double rate);
  // Bhattacharyya coefficient of two histograms (1: identical).
  double similarity(const TargetModel& other) const;

 private:
  std::vector<float> q_;
};

}  // namespace triact
