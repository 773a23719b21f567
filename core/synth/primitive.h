#pragma once
// Analytic primitives of the synthetic scene, intersected exactly by viewing rays.

#include <Eigen/Core>
#include <cstdint>

#include "core/synth/texture.h"

namespace triact::synth {

enum class Shape : uint8_t {
  kEllipsoid,  // semi-axes size
  kBox,        // half extents size
  kCylinder,   // radius size.x (= size.y), half length size.z along the local z axis, capped
  kRectangle,  // flat rectangle in the local z = 0 plane, half extents size.x, size.y
};

struct Primitive {
  Shape shape = Shape::kBox;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();         // world, mm
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();   // object frame -> world
  Eigen::Vector3d size = Eigen::Vector3d::Constant(50.0);   // see Shape
  Material material;
  int object_id = 0;  // what the primitive belongs to (body part, furniture ...)

  // Nearest intersection of the ray origin + t * dir (t > t_min) with the surface.
  // Returns false when there is none; on a hit writes t and the unit normal in the
  // object frame and the hit point in the object frame.
  bool intersect(const Eigen::Vector3d& origin_local, const Eigen::Vector3d& dir_local, double t_min, double* t,
                 Eigen::Vector3d* normal_local) const;
  // The eight corners of a box that bounds the primitive, world coordinates.
  void boundingCorners(Eigen::Vector3d corners[8]) const;
};

// A primitive along the segment a-b (an ellipsoid or a cylinder of the given radius),
// e.g. a limb between two joints.
Primitive limbBetween(Shape shape, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius,
                      const Material& material, int object_id, double overlap = 0.0);

}  // namespace triact::synth
