#include "core/geometry/camera.h"

#include <Eigen/LU>
#include <cmath>

namespace triact {

Eigen::Vector2d Camera::distort(const Eigen::Vector2d& n) const {
  const double k1 = dist[0], k2 = dist[1], p1 = dist[2], p2 = dist[3], k3 = dist[4];
  const double x = n.x(), y = n.y();
  const double r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
  return {x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x),
          y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y};
}

Eigen::Matrix2d Camera::distortJacobian(const Eigen::Vector2d& n) const {
  const double k1 = dist[0], k2 = dist[1], p1 = dist[2], p2 = dist[3], k3 = dist[4];
  const double x = n.x(), y = n.y();
  const double r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
  const double dradial = k1 + r2 * (2.0 * k2 + 3.0 * k3 * r2);  // d radial / d r2
  Eigen::Matrix2d J;
  J(0, 0) = radial + x * dradial * 2.0 * x + 2.0 * p1 * y + p2 * 6.0 * x;
  J(0, 1) = x * dradial * 2.0 * y + 2.0 * p1 * x + p2 * 2.0 * y;
  J(1, 0) = y * dradial * 2.0 * x + p1 * 2.0 * x + 2.0 * p2 * y;
  J(1, 1) = radial + y * dradial * 2.0 * y + p1 * 6.0 * y + 2.0 * p2 * x;
  return J;
}

Eigen::Vector2d Camera::undistort(const Eigen::Vector2d& d) const {
  if (!hasDistortion()) return d;
  Eigen::Vector2d n = d;
  for (int it = 0; it < 30; ++it) {
    const Eigen::Vector2d r = distort(n) - d;
    if (r.squaredNorm() < 1e-26) break;
    n -= distortJacobian(n).lu().solve(r);
  }
  return n;
}

Eigen::Vector2d Camera::normalizedToPixel(const Eigen::Vector2d& d) const {
  return {K(0, 0) * d.x() + K(0, 1) * d.y() + K(0, 2), K(1, 1) * d.y() + K(1, 2)};
}

Eigen::Vector2d Camera::pixelToNormalized(const Eigen::Vector2d& p) const {
  const double y = (p.y() - K(1, 2)) / K(1, 1);
  const double x = (p.x() - K(0, 2) - K(0, 1) * y) / K(0, 0);
  return {x, y};
}

Eigen::Vector2d Camera::projectCamera(const Eigen::Vector3d& c) const {
  return normalizedToPixel(distort(Eigen::Vector2d(c.x() / c.z(), c.y() / c.z())));
}

Eigen::Vector3d Camera::backProject(const Eigen::Vector2d& pixel, double z) const {
  const Eigen::Vector2d n = undistort(pixelToNormalized(pixel));
  return toWorld(Eigen::Vector3d(n.x() * z, n.y() * z, z));
}

Eigen::Vector3d Camera::rayDirection(const Eigen::Vector2d& pixel) const {
  const Eigen::Vector2d n = undistort(pixelToNormalized(pixel));
  return (R.transpose() * Eigen::Vector3d(n.x(), n.y(), 1.0)).normalized();
}

double Camera::pixelFootprint(double z) const { return z / std::sqrt(K(0, 0) * K(1, 1)); }

bool Camera::inImage(const Eigen::Vector2d& p, double margin) const {
  return p.x() >= -0.5 + margin && p.y() >= -0.5 + margin && p.x() < width - 0.5 - margin &&
         p.y() < height - 0.5 - margin;
}

}  // namespace triact
