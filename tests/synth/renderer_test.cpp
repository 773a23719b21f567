#include "core/synth/renderer.h"

#include <gtest/gtest.h>

#include <cmath>

namespace triact::synth {
namespace {

Camera camera(bool distorted) {
  Camera cam;
  cam.width = 320;
  cam.height = 240;
  cam.K << 400.0, 0.0, 159.5, 0.0, 400.0, 119.5, 0.0, 0.0, 1.0;
  if (distorted) cam.dist << -0.05, 0.01, 0.0, 0.0, 0.0;
  return cam;
}

TEST(Renderer, SphereDepthAreaAndId) {
  const CameraRenderer r(camera(false));
  Primitive s;
  s.shape = Shape::kEllipsoid;
  s.center = {0, 0, 2000};
  s.size = {100, 100, 100};
  s.object_id = 7;
  RenderBuffers b = r.clearBuffers();
  r.render({s}, Lighting{}, &b);
  const cv::Mat depth = r.depth(b);
  EXPECT_NEAR(depth.at<float>(120, 160), 1900.0f, 0.5f);  // the ray through the near pole
  EXPECT_EQ(depth.at<float>(0, 0), 0.0f);
  EXPECT_EQ(b.ids.at<int16_t>(120, 160), 7);
  EXPECT_EQ(b.ids.at<int16_t>(0, 0), -1);
  const double radius = 400.0 * std::tan(std::asin(0.05));
  const double area = cv::countNonZero(b.ids == 7);
  EXPECT_NEAR(area, M_PI * radius * radius, 0.03 * M_PI * radius * radius);
}

TEST(Renderer, DepthTestKeepsTheNearerSurface) {
  const CameraRenderer r(camera(true));
  Primitive far_box, near_box;
  far_box.center = {0, 0, 3000};
  far_box.size = {2000, 2000, 10};
  far_box.object_id = 1;
  near_box.center = {0, 0, 1500};
  near_box.size = {50, 50, 50};
  near_box.object_id = 2;
  for (int order = 0; order < 2; ++order) {
    RenderBuffers b = r.clearBuffers();
    if (order == 0) r.render({far_box, near_box}, Lighting{}, &b);
    else r.render({near_box, far_box}, Lighting{}, &b);
    EXPECT_EQ(b.ids.at<int16_t>(120, 160), 2);
    EXPECT_EQ(b.ids.at<int16_t>(5, 5), 1);
    EXPECT_NEAR(r.depth(b).at<float>(120, 160), 1450.0f, 0.5f);
  }
}

TEST(Renderer, FootprintCoversEverythingTheShapeHits) {
  // Render with the footprint and compare with casting every pixel (a full-image primitive).
  const CameraRenderer r(camera(true));
  Primitive e;
  e.shape = Shape::kEllipsoid;
  e.center = {250, -150, 1200};
  e.size = {120, 40, 60};
  const cv::Rect fp = r.footprint(e);
  int outside = 0;
  for (int v = 0; v < 240; ++v)
    for (int u = 0; u < 320; ++u) {
      const Eigen::Vector3d d = r.camera().rayDirection({double(u), double(v)});
      double t;
      Eigen::Vector3d n;
      const Eigen::Matrix3d Rt = e.rotation.transpose();
      if (e.intersect(Rt * (r.camera().center() - e.center), Rt * d, 1.0, &t, &n) && !fp.contains({u, v})) ++outside;
    }
  EXPECT_EQ(outside, 0);
  EXPECT_LT(fp.area(), 320 * 240 / 4);
}

}  // namespace
}  // namespace triact::synth
