#pragma once
// The small-baseline trinocular rig: cam0 (reference), cam1 and cam2 (its partners, on any
// side of it), the time between frame triples, and the world's up direction where known.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/camera.h"

namespace triact {

constexpr int kNumCameras = 3;

struct Rig {
  std::array<Camera, kNumCameras> cameras;
  double frame_interval_ms = 71.0;  // time between frame triples
  std::optional<Eigen::Vector3d> up;  // unit, world: against gravity (rig.yaml's optional `up`)

  const Camera& cam(int i) const { return cameras.at(i); }
  // cam0 as if mounted upright: turned about its optical axis so that `up` points up its image
  // (cam0 itself without `up`, or when it is upright already). Stages 2 and 3 read "up in the
  // image" and "lateral" in these axes, so that no rule depends on how the rig is mounted.
  Camera uprightCam0() const;
  // Up as cam0 sees it: `up` turned into cam0's image plane (cam0's image up without `up`).
  Eigen::Vector3d imageUp() const { return -uprightCam0().R.row(1).transpose(); }
  // Distance between the optical centres of cameras i and j, mm.
  double baseline(int i, int j) const { return (cameras.at(i).center() - cameras.at(j).center()).norm(); }
};

// The axes of `cam` turned about its optical axis so that `up` points up its image: rows x
// (right), y (down), z (the optical axis), world -> these axes. This is the camera as if it
// were mounted upright; a camera already upright within 1e-9 rad (or one looking along up)
// keeps its own axes exactly.
Eigen::Matrix3d uprightAxes(const Camera& cam, const Eigen::Vector3d& up);
// The angle (radians, counter-clockwise as the image is seen) by which the camera's image
// must be turned to be upright: 0 upright, pi upside down.
double uprightRoll(const Camera& cam, const Eigen::Vector3d& up);
// Where camera `partner` lies as seen from cam0's image: "right of", "left of", "below",
// "above", or a diagonal such as "right of and below" (a component over a third of the other
// counts); followed by "cam0" it reads as a sentence.
std::string partnerDirection(const Rig& rig, int partner);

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
