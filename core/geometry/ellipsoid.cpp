#include "core/geometry/ellipsoid.h"

#include <Eigen/Dense>
#include <cmath>

namespace triact {

Eigen::Matrix3d Ellipsoid::orientation() const {
  Eigen::Matrix3d Rz;
  const double c = std::cos(theta), s = std::sin(theta);
  Rz << c, -s, 0, s, c, 0, 0, 0, 1;
  return reference.transpose() * Rz;
}

bool Ellipsoid::contains(const Eigen::Vector3d& world) const {
  const Eigen::Vector3d local = orientation().transpose() * (world - center);
  return (local.array() / axes.array()).square().sum() <= 1.0;
}

Eigen::Matrix2d ImageEllipse::shape() const {
  Eigen::Matrix2d U;
  U << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  return U * Eigen::Vector2d(major * major, minor * minor).asDiagonal() * U.transpose();
}

bool projectEllipsoid(const Ellipsoid& e, const Camera& cam, ImageEllipse* out) {
  // Dual quadric of the ellipsoid in world coordinates.
  Eigen::Matrix4d H = Eigen::Matrix4d::Identity();
  H.topLeftCorner<3, 3>() = e.orientation();
  H.topRightCorner<3, 1>() = e.center;
  const Eigen::Vector4d d(e.axes.x() * e.axes.x(), e.axes.y() * e.axes.y(), e.axes.z() * e.axes.z(), -1.0);
  const Eigen::Matrix4d Qstar = H * d.asDiagonal() * H.transpose();

  // Projection to normalised coordinates (K applied afterwards, with distortion).
  Eigen::Matrix<double, 3, 4> P;
  P << cam.R, cam.t;
  const Eigen::Matrix3d Cstar = P * Qstar * P.transpose();
  // The plane z_c = 0 through the optical centre misses the ellipsoid iff pi^T Q* pi < 0;
  // with the centre in front, the whole ellipsoid is then in front of the camera.
  if (!(Cstar(2, 2) < 0.0) || cam.depth(e.center) <= 0.0) return false;
  // Normalised so that N(2,2) = -1, N = [[M - m m^T, -m], [-m^T, -1]] for the ellipse
  // with centre m and shape M.
  const Eigen::Matrix3d N = Cstar / -Cstar(2, 2);
  const Eigen::Vector2d m = -N.block<2, 1>(0, 2);
  const Eigen::Matrix2d M = N.topLeftCorner<2, 2>() + m * m.transpose();

  // To pixels: the centre through distortion and K, the shape through their Jacobian.
  Eigen::Matrix2d Kj;
  Kj << cam.K(0, 0), cam.K(0, 1), 0.0, cam.K(1, 1);
  const Eigen::Matrix2d J = Kj * cam.distortJacobian(m);
  const Eigen::Matrix2d S = J * M * J.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(S);
  if (eig.info() != Eigen::Success || eig.eigenvalues()[0] <= 0.0) return false;
  out->center = cam.normalizedToPixel(cam.distort(m));
  out->major = std::sqrt(eig.eigenvalues()[1]);
  out->minor = std::sqrt(eig.eigenvalues()[0]);
  const Eigen::Vector2d v = eig.eigenvectors().col(1);
  out->angle = std::atan2(v.y(), v.x());
  return true;
}

}  // namespace triact
