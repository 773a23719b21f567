#pragma once
// cam0's depth map as a cloud of world points, for DepthCloudView. Kept free of Qt and
// VTK so that the geometry can be tested without a display.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "core/geometry/camera.h"

namespace triact {

struct DepthCloudOptions {
  int stride = 2;             // every stride-th pixel in u and v is used (1 = all); keeps 640x480 fast
  double min_depth_mm = 0.0;  // nearer pixels are left out (0 = no limit)
  double max_depth_mm = 0.0;  // farther pixels are left out (0 = no limit)

  // Throws triact::Error when a field is out of range.
  void check() const;
};

struct DepthCloud {
  std::vector<Eigen::Vector3f> points;  // world coordinates, mm
  std::vector<float> depths;            // camera depth of each point, mm (what colours it)
  float min_depth = 0.0f;               // range of `depths`; 0 and 0 when empty
  float max_depth = 0.0f;

  size_t size() const { return points.size(); }
  bool empty() const { return points.empty(); }
};

// Back-projects depth maps of one camera. Undistortion is iterative, so the viewing ray of
// every sampled pixel is computed once here and scaled per frame: for camera depth z,
// camera.backProject(p, z) = C + z * (camera.backProject(p, 1) - C), C the optical centre.
class DepthCloudBuilder {
 public:
  DepthCloudBuilder(const Camera& camera, const DepthCloudOptions& options);

  // `depth`: CV_16UC1 in mm, 0 = no depth, of the camera's image size. Throws triact::Error
  // for another type or size.
  DepthCloud build(const cv::Mat& depth) const;

  const Camera& camera() const { return camera_; }
  const DepthCloudOptions& options() const { return options_; }

 private:
  Camera camera_;
  DepthCloudOptions options_;
  Eigen::Vector3d center_;
  int cols_ = 0;                       // sampled pixels per row
  std::vector<Eigen::Vector3d> rays_;  // backProject(p, 1) - C, row-major over sampled pixels
};

}  // namespace triact
