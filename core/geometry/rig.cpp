#include "core/geometry/rig.h"

#include <Eigen/Dense>
#include <cmath>

namespace triact {

namespace {

double rmsError(const Rig& rig, const std::vector<PixelObservation>& obs, const Eigen::Vector3d& X) {
  double sum = 0.0;
  for (const auto& o : obs) sum += (rig.cam(o.camera).project(X) - o.pixel).squaredNorm();
  return std::sqrt(sum / static_cast<double>(obs.size()));
}

// `up` in the camera's image plane (x, y of the camera), unit; none when it lies along the axis.
std::optional<Eigen::Vector2d> upInImage(const Camera& cam, const Eigen::Vector3d& up) {
  const Eigen::Vector3d c = cam.R * up.normalized();
  const Eigen::Vector2d p(c.x(), c.y());
  if (!(p.norm() > 1e-9)) return std::nullopt;
  return p.normalized();
}

}  // namespace

double uprightRoll(const Camera& cam, const Eigen::Vector3d& up) {
  const auto p = upInImage(cam, up);
  return p ? std::atan2(p->x(), -p->y()) : 0.0;
}

Eigen::Matrix3d uprightAxes(const Camera& cam, const Eigen::Vector3d& up) {
  const auto p = upInImage(cam, up);
  if (!p || std::abs(std::atan2(p->x(), -p->y())) < 1e-9) return cam.R;
  const Eigen::Vector3d z = cam.R.row(2).transpose();
  const Eigen::Vector3d y = -(cam.R.transpose() * Eigen::Vector3d(p->x(), p->y(), 0.0)).normalized();
  Eigen::Matrix3d axes;
  axes.row(0) = y.cross(z).transpose();
  axes.row(1) = y.transpose();
  axes.row(2) = z.transpose();
  return axes;
}

Camera Rig::uprightCam0() const {
  Camera c = cam(0);
  if (!up) return c;
  const Eigen::Matrix3d axes = uprightAxes(c, *up);
  if (axes == c.R) return c;
  const Eigen::Vector3d centre = c.center();
  c.R = axes;
  c.t = -axes * centre;
  return c;
}

std::string partnerDirection(const Rig& rig, int partner) {
  const Eigen::Vector3d d = rig.cam(0).toCamera(rig.cam(partner).center());
  const std::string h = d.x() >= 0.0 ? "right of" : "left of", v = d.y() >= 0.0 ? "below" : "above";
  const double ax = std::abs(d.x()), ay = std::abs(d.y());
  if (ax >= 3.0 * ay) return h;
  if (ay >= 3.0 * ax) return v;
  return h + " and " + v;
}

std::optional<Triangulation> triangulate(const Rig& rig, const std::vector<PixelObservation>& obs) {
  if (obs.size() < 2) return std::nullopt;
  // Linear estimate: each undistorted ray gives two rows of A [X;1] = 0.
  Eigen::MatrixXd A(2 * obs.size(), 4);
  for (size_t i = 0; i < obs.size(); ++i) {
    const Camera& cam = rig.cam(obs[i].camera);
    const Eigen::Vector2d n = cam.undistort(cam.pixelToNormalized(obs[i].pixel));
    Eigen::Matrix<double, 3, 4> P;
    P << cam.R, cam.t;
    A.row(2 * i) = n.x() * P.row(2) - P.row(0);
    A.row(2 * i + 1) = n.y() * P.row(2) - P.row(1);
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullV);
  const Eigen::Vector4d h = svd.matrixV().col(3);
  if (std::abs(h[3]) < 1e-12) return std::nullopt;
  Eigen::Vector3d X = h.head<3>() / h[3];

  // Gauss-Newton on the pixel reprojection error, numeric Jacobian of the projection.
  for (int it = 0; it < 10; ++it) {
    Eigen::MatrixXd J(2 * obs.size(), 3);
    Eigen::VectorXd r(2 * obs.size());
    for (size_t i = 0; i < obs.size(); ++i) {
      const Camera& cam = rig.cam(obs[i].camera);
      const Eigen::Vector2d p = cam.project(X);
      r.segment<2>(2 * i) = p - obs[i].pixel;
      for (int k = 0; k < 3; ++k) {
        Eigen::Vector3d Xd = X;
        const double step = 1e-4 * std::max(1.0, std::abs(X[k]));
        Xd[k] += step;
        J.block<2, 1>(2 * i, k) = (cam.project(Xd) - p) / step;
      }
    }
    const Eigen::Vector3d delta = (J.transpose() * J).ldlt().solve(-J.transpose() * r);
    if (!delta.allFinite()) break;
    X += delta;
    if (delta.norm() < 1e-9) break;
  }
  for (const auto& o : obs)
    if (rig.cam(o.camera).depth(X) <= 0.0) return std::nullopt;
  return Triangulation{X, rmsError(rig, obs, X)};
}

}  // namespace triact
