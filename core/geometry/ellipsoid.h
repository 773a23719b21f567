#pragma once
// The object model of the method (paper Sec. 2): an ellipsoid with pose (c, theta),
// centre c in world coordinates and rotation theta about cam0's depth axis (objects are
// taken as parallel to the image plane), and semi-axes (a, b, c): a and b in cam0's image
// plane rotated by theta, c along cam0's depth axis.

#include <Eigen/Core>

#include "core/geometry/camera.h"

namespace triact {

struct Ellipsoid {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();      // world, mm
  double theta = 0.0;                                    // rad, about cam0's depth axis
  Eigen::Vector3d axes = Eigen::Vector3d::Constant(50);  // semi-axes a, b, c, mm
  // Rotation world -> cam0; theta and the axes are expressed in cam0's orientation.
  Eigen::Matrix3d reference = Eigen::Matrix3d::Identity();

  // Rotation ellipsoid frame -> world (columns: the directions of a, b, c).
  Eigen::Matrix3d orientation() const;
  // True when a world point lies inside (or on) the ellipsoid.
  bool contains(const Eigen::Vector3d& world) const;
};

// An ellipse in an image: centre (px), semi-axes (major >= minor, px), angle of the
// major axis from the u axis (rad, towards +v).
struct ImageEllipse {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double major = 0.0;
  double minor = 0.0;
  double angle = 0.0;
  // (x - c)^T S^-1 (x - c) = 1 with S the shape matrix.
  Eigen::Matrix2d shape() const;
};

// The outline of the ellipsoid in a camera: exact for the pinhole part (the dual quadric
// projected, C* = P Q* P^T), with lens distortion applied to the centre and, to first
// order, to the shape. Returns false when the ellipsoid is not fully in front of the camera.
bool projectEllipsoid(const Ellipsoid& e, const Camera& cam, ImageEllipse* out);

}  // namespace triact
