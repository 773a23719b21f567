#pragma once
// The world's up direction estimated from a static scene seen by a camera: the bench and the
// floor are large planes, parallel, one above the other, both seen from above.

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace triact {

struct UpEstimateOptions {
  int max_planes = 8;              // planes found one after another by RANSAC
  int iterations = 400;            // RANSAC samples per plane
  double inlier_mm = 25.0;         // a point within this of a plane lies on it
  double min_fraction = 0.02;      // a plane holds at least this fraction of the points
  double parallel_deg = 12.0;      // two planes within this angle are parallel
  double perpendicular_deg = 12.0;  // ... within this of a right angle perpendicular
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

// Up from `points` (world, mm) seen from `camera_centre`: the planes of the scene by RANSAC,
// then the normal direction to which most of their points are perpendicular (the walls and
// the faces of things stand on the floor and the bench), seen from above (the camera looks
// down on the bench), made exactly perpendicular to the largest wall. This holds for a camera
// that looks at the bench from the front or the side; one that looks steeply down on it sees
// more of the horizontal planes than of the walls and needs `up` in rig.yaml. None when no
// plane has another perpendicular to it.
std::optional<UpEstimate> estimateUp(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& camera_centre,
                                     const UpEstimateOptions& options = {});

}  // namespace triact
