#include "core/sceneflow/stereo.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>

#include "core/synth/renderer.h"

namespace triact {
namespace {

// The generator's kind of rig: small distortion and mis-alignment.
Rig testRig() {
  Rig rig;
  for (auto& cam : rig.cameras) {
    cam.K << 800.0, 0.0, 319.5, 0.0, 800.0, 239.5, 0.0, 0.0, 1.0;
    cam.dist << -0.03, 0.005, 0.0, 0.0, 0.0;
  }
  rig.cameras[1].R = Eigen::AngleAxisd(0.003, Eigen::Vector3d(0.2, 1.0, 0.1).normalized()).toRotationMatrix();
  rig.cameras[1].t = -rig.cameras[1].R * Eigen::Vector3d(150.0, 0.0, 0.0);
  rig.cameras[2].R = Eigen::AngleAxisd(0.003, Eigen::Vector3d(1.0, 0.1, 0.2).normalized()).toRotationMatrix();
  rig.cameras[2].t = -rig.cameras[2].R * Eigen::Vector3d(0.0, 150.0, 0.0);
  return rig;
}

// Renders a textured fronto-parallel plane at `depth` into the three cameras.
std::array<cv::Mat, 3> renderPlane(const Rig& rig, double depth) {
  synth::Primitive plane;
  plane.shape = synth::Shape::kRectangle;
  plane.center = Eigen::Vector3d(0.0, 0.0, depth);
  plane.size = Eigen::Vector3d(4000.0, 4000.0, 0.0);
  plane.material.texture = synth::Texture::kNoise;
  plane.material.albedo = 0.5f;
  plane.material.amplitude = 0.3f;
  plane.material.scale = 12.0f;
  std::array<cv::Mat, 3> images;
  for (int c = 0; c < 3; ++c) {
    const synth::CameraRenderer r(rig.cam(c));
    synth::RenderBuffers b = r.clearBuffers();
    r.render({plane}, synth::Lighting{}, &b);
    cv::Mat grey = b.radiance * 255.0;
    grey.convertTo(images[c], CV_8U);
  }
  return images;
}

TEST(TrinocularStereo, PlaneAtAKnownDepthComesBackAtThatDepth) {
  const Rig rig = testRig();
  for (double depth : {2200.0, 3000.0}) {
    const TrinocularStereo stereo(rig, StereoOptions{});
    const StereoResult r = stereo.compute(renderPlane(rig, depth));
    ASSERT_GT(r.points.size(), 0.7 * r.grid.area()) << depth;
    std::vector<double> errors;
    int both = 0;
    for (const auto& p : r.points) {
      errors.push_back(std::abs(p.world.z() - depth));
      both += p.pairs == 3;
      // Each point is seen at its own cam0 pixel.
      const Eigen::Vector2d px = rig.cam(0).project(p.world.cast<double>());
      EXPECT_LT(std::hypot(px.x() - p.pixel.x, px.y() - p.pixel.y), 1e-2);
    }
    std::sort(errors.begin(), errors.end());
    // One pixel of disparity at 3 m is 75 mm; the median must be far below.
    EXPECT_LT(errors[errors.size() / 2], 15.0) << depth;
    EXPECT_LT(errors[errors.size() * 9 / 10], 40.0) << depth;
    EXPECT_GT(both, 0.8 * r.points.size());  // both pairs see a textured plane
  }
}

TEST(TrinocularStereo, VerticalPairAloneFindsHorizontalStripes) {
  // Horizontal stripes carry no horizontal disparity: only the vertical pair can match them.
  const Rig rig = testRig();
  std::array<cv::Mat, 3> images;
  for (int c = 0; c < 3; ++c) {
    // Each pixel's ray meets the plane z = 2500 mm at world height Y: stripes 30 mm apart.
    images[c].create(480, 640, CV_8UC1);
    for (int v = 0; v < 480; ++v)
      for (int u = 0; u < 640; ++u) {
        const Eigen::Vector3d o = rig.cam(c).center(), d = rig.cam(c).rayDirection({double(u), double(v)});
        const double Y = o.y() + d.y() * (2500.0 - o.z()) / d.z();
        images[c].at<uint8_t>(v, u) = cv::saturate_cast<uint8_t>(128.0 + 70.0 * std::sin(2 * M_PI * Y / 30.0));
      }
  }
  const StereoResult r = TrinocularStereo(rig, StereoOptions{}).compute(images);
  int vertical_only = 0;
  for (const auto& p : r.points) vertical_only += p.pairs == 2;
  EXPECT_GT(vertical_only, 0.5 * r.points.size());
}

TEST(TrinocularStereo, RejectsBadOptions) {
  StereoOptions o;
  o.downsample = 3;
  EXPECT_ANY_THROW(o.check());
  o = StereoOptions{};
  o.max_depth_mm = 100.0;
  EXPECT_ANY_THROW(TrinocularStereo(testRig(), o));
}

}  // namespace
}  // namespace triact
