#pragma once
// Graph-based clustering of the moving 3D points into objects (method.md, stage 1, step 4)
// and their approximation by ellipsoids (step 5). [ours] Two moving points are joined by an
// edge when they are closer than a distance and move alike; objects are the connected
// components with a minimum number of points.

#include <Eigen/Core>
#include <vector>

#include "core/geometry/ellipsoid.h"

namespace triact {

struct ClusteringOptions {
  int neighbours = 6;                           // edges are looked for among a point's nearest neighbours
  double max_distance_mm = 60.0;                // edge: points closer than this (3D)
  double max_velocity_difference_mm_s = 350.0;  // edge: and velocities closer than this
  int min_points = 60;                          // smaller components are not objects
  double max_semi_axis_mm = 110.0;              // a longer component whose ends move differently is
                                                // halved across its major axis, again and again, into
                                                // body-part-sized objects (an arm: upper arm, forearm, hand)
  double split_velocity_difference_mm_s = 0.0;  // ... "differently": the halves' mean velocities differ more
                                                // (0: every long component is halved). Keeping alike-moving
                                                // halves whole gives fewer objects (25 mm/s: 25 instead of 30
                                                // a frame) but found the hand in 82 % of the frames, not 99.8 %
  double max_rigid_semi_axis_mm = 300.0;        // longer than this a component is halved anyway
  double axis_sigmas = 2.0;                     // ellipsoid semi-axes in standard deviations
  double min_axis_mm = 25.0;                    // no semi-axis below this
  void check() const;                           // throws triact::Error naming the option
};

// Connected components of the graph over `positions` (indices into it), largest first, with
// long components cut into pieces as the options say.
std::vector<std::vector<int>> clusterPoints(const std::vector<Eigen::Vector3f>& positions,
                                            const std::vector<Eigen::Vector3f>& velocities,
                                            const ClusteringOptions& options);

// The ellipsoid of a cluster: centre from the points (the depth pushed back by half the
// depth axis: a camera sees only the near side), theta and the lateral axes from the
// points' spread in cam0's image plane. `cam0_rotation` is cam0's world -> camera rotation.
Ellipsoid fitEllipsoid(const std::vector<Eigen::Vector3f>& positions, const std::vector<int>& members,
                       const Eigen::Matrix3d& cam0_rotation, const Eigen::Vector3d& cam0_translation,
                       const ClusteringOptions& options);

}  // namespace triact
