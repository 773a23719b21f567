#pragma once
// The small-baseline trinocular rig: cam0 (reference), cam1 (horizontal partner),
// cam2 (vertical partner), and the time between frame triples.

#include <array>
#include <optional>
#include <vector>

#include "core/geometry/camera.h"

namespace triact {

constexpr int kNumCameras = 3;

struct Rig {
  std::array<Camera, kNumCameras> cameras;
  double frame_interval_ms = 71.0;  // time between frame triples

  const Camera& cam(int i) const { return cameras.at(i); }
  // Distance between the optical centres of cameras i and j, mm.
  double baseline(int i, int j) const { return (cameras.at(i).center() - cameras.at(j).center()).norm(); }
};

// One observation of a point: a camera index and the pixel where it is seen.
struct PixelObservation {
  int camera = 0;
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
};

struct Triangulation {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // world, mm
  double rms_reprojection_error = 0.0;              // px
};

// Multi-view triangulation: linear (DLT on undistorted rays) followed by Gauss-Newton
// refinement of the reprojection error. Needs two or more observations; returns nothing
// when the rays are degenerate or the point lies behind a camera.
std::optional<Triangulation> triangulate(const Rig& rig, const std::vector<PixelObservation>& observations);

}  // namespace triact
