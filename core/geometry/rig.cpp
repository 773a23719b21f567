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

}  // namespace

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
