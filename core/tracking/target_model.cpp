#include "core/tracking/target_model.h"

#include <cmath>

#include "core/util/error.h"

namespace triact {

void TargetModelOptions::check() const {
  if (bins < 2 || bins > 256) throw Error("target model option bins: expected 2 to 256");
  if (!(grid_pixels > 0.0)) throw Error("target model option grid_pixels: expected a positive spacing");
  if (update_rate < 0.0 || update_rate > 1.0) throw Error("target model option update_rate: expected 0 to 1");
}

float meanGrey(const Eigen::Vector3d& world, const std::array<cv::Mat, 3>& images, const Rig& rig) {
  float sum = 0.0f;
  int n = 0;
  for (int c = 0; c < 3; ++c) {
    const Camera& cam = rig.cam(c);
    const Eigen::Vector3d xc = cam.toCamera(world);
    if (xc.z() <= 0.0) continue;
    const Eigen::Vector2d px = cam.projectCamera(xc);
    const cv::Mat& im = images[c];
    const int u = static_cast<int>(std::floor(px.x())), v = static_cast<int>(std::floor(px.y()));
    if (u < 0 || v < 0 || u + 1 >= im.cols || v + 1 >= im.rows) continue;
    const float fu = static_cast<float>(px.x() - u), fv = static_cast<float>(px.y() - v);
    const uint8_t* r0 = im.ptr<uint8_t>(v) + u;
    const uint8_t* r1 = im.ptr<uint8_t>(v + 1) + u;
    sum += (1 - fv) * ((1 - fu) * r0[0] + fu * r0[1]) + fv * ((1 - fu) * r1[0] + fu * r1[1]);
    ++n;
  }
  return n ? sum / n : -1.0f;
}

TargetModel TargetModel::fromEllipsoid(const Ellipsoid& e, const std::array<cv::Mat, 3>& images, const Rig& rig,
                                       const TargetModelOptions& o) {
  TargetModel model(o.bins);
  const Camera& cam0 = rig.cam(0);
  const double step_mm = o.grid_pixels * cam0.pixelFootprint(std::max(1.0, cam0.depth(e.center)));
  const Eigen::Matrix3d R = e.orientation();
  const Eigen::Vector3d toward_camera = (cam0.center() - e.center).normalized();
  // Parametrise the surface by (phi, psi); the angular steps give about step_mm on it: each
  // ring of constant psi gets as many points as its circumference needs (fewer towards the
  // poles), and each point stands for its share of the ring.
  const double a = e.axes.x(), b = e.axes.y(), c = e.axes.z();
  const int n_phi = std::max(8, static_cast<int>(std::ceil(2.0 * M_PI * std::max(a, b) / step_mm)));
  const int n_psi = std::max(4, static_cast<int>(std::ceil(M_PI * std::max({a, b, c}) / step_mm)));
  double total = 0.0;
  for (int j = 1; j < n_psi; ++j) {
    const double psi = M_PI * j / n_psi;
    const int n_ring = std::max(8, static_cast<int>(std::ceil(n_phi * std::sin(psi))));
    // Surface elements shrink towards the poles of the parametrisation.
    const double area = std::sin(psi) * n_phi / n_ring;
    for (int i = 0; i < n_ring; ++i) {
      const double phi = 2.0 * M_PI * i / n_ring;
      const Eigen::Vector3d unit(std::cos(phi) * std::sin(psi), std::sin(phi) * std::sin(psi), std::cos(psi));
      const Eigen::Vector3d local = e.axes.cwiseProduct(unit);
      const Eigen::Vector3d normal = R * unit.cwiseQuotient(e.axes).normalized();
      if (normal.dot(toward_camera) <= 0.0) continue;  // the far side is not seen
      // Epanechnikov profile of the lateral distance (in units of the lateral axes).
      const double r2 = (local.x() / a) * (local.x() / a) + (local.y() / b) * (local.y() / b);
      const double w = std::max(0.0, 1.0 - r2);
      if (w <= 0.0) continue;
      const float grey = meanGrey(e.center + R * local, images, rig);
      if (grey < 0.0f) continue;
      model.q_[model.binOf(grey)] += static_cast<float>(w * area);
      total += w * area;
    }
  }
  if (total > 0.0)
    for (auto& v : model.q_) v = static_cast<float>(v / total);
  return model;
}

void TargetModel::update(const TargetModel& observed, double rate) {
  if (observed.empty() || observed.bins() != bins()) return;
  double total = 0.0;
  for (float v : observed.q_) total += v;
  if (total <= 0.0) return;  // nothing was observed: keep the model
  for (int i = 0; i < bins(); ++i) q_[i] = static_cast<float>((1.0 - rate) * q_[i] + rate * observed.q_[i]);
}

double TargetModel::similarity(const TargetModel& other) const {
  if (other.bins() != bins()) return 0.0;
  double s = 0.0;
  for (int i = 0; i < bins(); ++i) s += std::sqrt(static_cast<double>(q_[i]) * other.q_[i]);
  return s;
}

}  // namespace triact
