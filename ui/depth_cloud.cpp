#include "ui/depth_cloud.h"

#include <algorithm>
#include <string>

#include "core/util/error.h"

namespace triact {

void DepthCloudOptions::check() const {
  if (stride < 1) throw Error("depth cloud: stride must be 1 or more, got " + std::to_string(stride));
  if (min_depth_mm < 0.0 || max_depth_mm < 0.0) throw Error("depth cloud: depth limits must not be negative");
  if (max_depth_mm > 0.0 && min_depth_mm > max_depth_mm)
    throw Error("depth cloud: min_depth_mm " + std::to_string(min_depth_mm) + " is above max_depth_mm " +
                std::to_string(max_depth_mm));
}

DepthCloudBuilder::DepthCloudBuilder(const Camera& camera, const DepthCloudOptions& options)
    : camera_(camera), options_(options), center_(camera.center()) {
  options_.check();
  const int s = options_.stride;
  cols_ = (camera_.width + s - 1) / s;
  const int rows = (camera_.height + s - 1) / s;
  rays_.reserve(static_cast<size_t>(cols_) * rows);
  for (int v = 0; v < camera_.height; v += s)
    for (int u = 0; u < camera_.width; u += s)
      rays_.push_back(camera_.backProject(Eigen::Vector2d(u, v), 1.0) - center_);
}

DepthCloud DepthCloudBuilder::build(const cv::Mat& depth) const {
  if (depth.type() != CV_16UC1)
    throw Error("depth cloud: depth map must be 16-bit (CV_16UC1), got OpenCV type " + std::to_string(depth.type()));
  if (depth.cols != camera_.width || depth.rows != camera_.height)
    throw Error("depth cloud: depth map is " + std::to_string(depth.cols) + "x" + std::to_string(depth.rows) +
                ", the camera's images are " + std::to_string(camera_.width) + "x" + std::to_string(camera_.height));
  const double near = options_.min_depth_mm;
  const double far = options_.max_depth_mm > 0.0 ? options_.max_depth_mm : 1e300;
  const int s = options_.stride;
  DepthCloud cloud;
  cloud.points.reserve(rays_.size());
  cloud.depths.reserve(rays_.size());
  for (int v = 0, row = 0; v < depth.rows; v += s, ++row) {
    const uint16_t* line = depth.ptr<uint16_t>(v);
    const Eigen::Vector3d* rays = rays_.data() + static_cast<size_t>(row) * cols_;
    for (int u = 0, col = 0; u < depth.cols; u += s, ++col) {
      const double z = line[u];
      if (z == 0.0 || z < near || z > far) continue;
      cloud.points.push_back((center_ + z * rays[col]).cast<float>());
      cloud.depths.push_back(static_cast<float>(z));
    }
  }
  if (!cloud.empty()) {
    const auto [lo, hi] = std::minmax_element(cloud.depths.begin(), cloud.depths.end());
    cloud.min_depth = *lo;
    cloud.max_depth = *hi;
  }
  return cloud;
}

}  // namespace triact
