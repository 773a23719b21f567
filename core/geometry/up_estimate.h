#pragma once
// The world's up direction estimated from a static scene seen by a camera: the bench and the
// floor are large planes, parallel, one above the other, both seen from above.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "core/geometry/camera.h"

namespace triact {

struct UpEstimateOptions {
  int max_planes = 8;              // planes found one after another by RANSAC
  int iterations = 400;            // RANSAC samples per plane
  double inlier_px = 0.3;          // a point within this disparity (px) of a plane lies on it
  double min_fraction = 0.02;      // a plane holds at least this fraction of the points
  double parallel_deg = 12.0;      // two planes within this angle are parallel
  double perpendicular_deg = 12.0;  // ... within this of a right angle perpendicular
  double max_face_on = 0.75;       // |cosine| of a candidate up with the optical axis, at most
  unsigned seed = 1;               // RANSAC's samples: same points, same estimate
};

// One plane of the scene: unit normal towards the camera, and its points.
struct ScenePlane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double offset = 0.0;  // normal . x = offset on the plane
  size_t points = 0;
};

struct UpEstimate {
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();  // unit, world
  std::vector<ScenePlane> planes;                 // the horizontal planes it came from, then the wall
};

// Up from `points` (world, mm) seen by `camera` (stereo's reference): the planes of
// the scene by RANSAC; of their normals (towards the camera, so seen from above: the camera
// looks down on the bench) that are not seen face on (walls facing the camera), the one with
// the most points on planes parallel (floor, bench, shelves) or perpendicular (the walls and
// the faces of things standing there) to it, made exactly perpendicular to the largest wall.
// This holds for a camera that looks at the bench from the front or the side, at up to about
// 40 degrees from level; one that looks steeply down needs `up` in rig.yaml. None when no
// plane qualifies.
// `focal_baseline`: the stereo's focal length (px) times its baseline (mm), for its noise.
std::optional<UpEstimate> estimateUp(const std::vector<Eigen::Vector3d>& points, const Camera& camera,
                                     double focal_baseline, const UpEstimateOptions& options = {});

}  // namespace triact
