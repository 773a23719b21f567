#pragma once
// A calibrated camera of the rig: pinhole intrinsics K, the OpenCV distortion model
// (k1 k2 p1 p2 k3) and the pose world -> camera (x_c = R X + t). Units: mm and pixels;
// image coordinates have their origin at the centre of the top-left pixel.

#include <Eigen/Core>

namespace triact {

struct Camera {
  int width = 640;                                     // image width, px
  int height = 480;                                    // image height, px
  Eigen::Matrix3d K = Eigen::Matrix3d::Identity();     // intrinsics
  Eigen::Matrix<double, 5, 1> dist = Eigen::Matrix<double, 5, 1>::Zero();  // k1 k2 p1 p2 k3
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();     // rotation world -> camera
  Eigen::Vector3d t = Eigen::Vector3d::Zero();         // translation world -> camera, mm

  double fx() const { return K(0, 0); }
  double fy() const { return K(1, 1); }
  bool hasDistortion() const { return !dist.isZero(0.0); }

  Eigen::Vector3d toCamera(const Eigen::Vector3d& world) const { return R * world + t; }
  Eigen::Vector3d toWorld(const Eigen::Vector3d& cam) const { return R.transpose() * (cam - t); }
  // Optical centre in world coordinates.
  Eigen::Vector3d center() const { return -R.transpose() * t; }
  // The optical axis (the camera's z axis, the direction it looks in), in world coordinates.
  Eigen::Vector3d opticalAxis() const { return R.row(2).transpose(); }
  // Depth (z in camera coordinates) of a world point.
  double depth(const Eigen::Vector3d& world) const { return R.row(2).dot(world) + t.z(); }

  // Normalised (undistorted) image coordinates -> distorted normalised coordinates.
  Eigen::Vector2d distort(const Eigen::Vector2d& normalized) const;
  // Inverse of distort(), by Newton iterations (exact to ~1e-12 within the image).
  Eigen::Vector2d undistort(const Eigen::Vector2d& distorted) const;
  // Jacobian of distort() at a normalised point.
  Eigen::Matrix2d distortJacobian(const Eigen::Vector2d& normalized) const;

  // Distorted normalised coordinates -> pixel, and back.
  Eigen::Vector2d normalizedToPixel(const Eigen::Vector2d& distorted) const;
  Eigen::Vector2d pixelToNormalized(const Eigen::Vector2d& pixel) const;

  // Projection of a point in camera coordinates (z > 0) / in world coordinates.
  Eigen::Vector2d projectCamera(const Eigen::Vector3d& cam) const;
  Eigen::Vector2d project(const Eigen::Vector3d& world) const { return projectCamera(toCamera(world)); }

  // The world point seen at `pixel` with camera depth z = depth (mm).
  Eigen::Vector3d backProject(const Eigen::Vector2d& pixel, double depth) const;
  // Unit direction (world) of the viewing ray through `pixel`.
  Eigen::Vector3d rayDirection(const Eigen::Vector2d& pixel) const;

  // Size of one pixel on a fronto-parallel plane at `depth`, mm (geometric mean of x and y).
  double pixelFootprint(double depth) const;
  bool inImage(const Eigen::Vector2d& pixel, double margin = 0.0) const;
};

}  // namespace triact
