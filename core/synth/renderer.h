#pragma once
// Ray casting of analytic primitives into one camera of the rig, with a depth test,
// Lambertian shading and solid textures. A primitive is only tested against the pixels of
// its projected bounding box, so the cost follows the image area it covers; the static part
// of a scene is rendered once and the moving part drawn over a copy of it every frame.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "core/geometry/camera.h"
#include "core/synth/primitive.h"

namespace triact::synth {

struct Lighting {
  Eigen::Vector3d direction = Eigen::Vector3d(0.3, -0.8, -0.5).normalized();  // towards the light, world
  double ambient = 0.35;                                                       // share of ambient light
  double diffuse = 0.65;                                                       // share of directional light
};

// Per-pixel result of casting the camera's rays.
struct RenderBuffers {
  cv::Mat range;     // CV_32F, distance along the ray (mm); +inf where nothing was hit
  cv::Mat radiance;  // CV_32F, reflectance x shading in [0, 1]
  cv::Mat ids;       // CV_16S, object id of the visible surface; -1 where nothing was hit
};

class CameraRenderer {
 public:
  explicit CameraRenderer(const Camera& camera);

  const Camera& camera() const { return camera_; }
  // Buffers with nothing hit.
  RenderBuffers clearBuffers() const;
  // Casts every pixel's ray at `primitives` and keeps the nearest surface in `buffers`
  // (depth test against what is already there). Runs over image rows in parallel.
  void render(const std::vector<Primitive>& primitives, const Lighting& lighting, RenderBuffers* buffers) const;
  // Depth z along the optical axis (mm) from the range buffer; 0 where nothing was hit.
  cv::Mat depth(const RenderBuffers& buffers) const;
  // The pixel rectangle [u0, u1) x [v0, v1) that may see the primitive.
  cv::Rect footprint(const Primitive& p) const;

 private:
  Camera camera_;
  Eigen::Vector3d origin_;          // optical centre, world
  std::vector<Eigen::Vector3d> rays_;  // unit ray direction per pixel (world), row-major
  cv::Mat z_per_range_;             // CV_32F, depth per unit range along each pixel's ray
};

}  // namespace triact::synth
