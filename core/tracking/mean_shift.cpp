#include "core/tracking/mean_shift.h"

#include <cmath>

#include "core/util/error.h"

namespace triact {

void MeanShiftOptions::check() const {
  if (!(search_scale >= 1.0)) throw Error("mean shift option search_scale: expected at least 1");
  if (!(grid_pixels > 0.0)) throw Error("mean shift option grid_pixels: expected a positive spacing");
  if (max_iterations < 1) throw Error("mean shift option max_iterations: expected at least 1");
  if (!(kernel_sigma > 0.0) || !(kernel_truncation > 0.0))
    throw Error("mean shift option kernel_sigma/kernel_truncation: expected positive numbers");
}

MeanShiftResult imageMeanShift(const Ellipsoid& start, const TargetModel& model, const std::array<cv::Mat, 3>& images,
                               const Rig& rig, const MeanShiftOptions& o) {
  MeanShiftResult result{start, 0, 0.0};
  if (model.empty()) return result;
  const Camera& cam0 = rig.cam(0);
  const Eigen::Matrix3d to_world = cam0.R.transpose();  // cam0 axes in world
  const Eigen::Vector3d ex = to_world.col(0), ey = to_world.col(1);
  const double step = o.grid_pixels * cam0.pixelFootprint(std::max(1.0, cam0.depth(start.center)));
  // The probability grid: points on the plane through the centre parallel to cam0's image
  // plane, sampled once; the kernel then moves over it.
  const double reach = o.search_scale * std::max(start.axes.x(), start.axes.y());
  const int n = std::max(3, static_cast<int>(std::ceil(reach / step)));
  std::vector<Eigen::Vector2d> offsets;
  std::vector<float> grey;
  offsets.reserve(static_cast<size_t>(2 * n + 1) * (2 * n + 1));
  std::vector<double> region(model.bins(), 0.0);
  for (int j = -n; j <= n; ++j)
    for (int i = -n; i <= n; ++i) {
      const Eigen::Vector2d off(i * step, j * step);
      const float g = meanGrey(start.center + off.x() * ex + off.y() * ey, images, rig);
      if (g < 0.0f) continue;
      offsets.push_back(off);
      grey.push_back(g);
      region[model.binOf(g)] += 1.0;
    }
  // [ours] The probability of a grid point is q(iBin(p)) as in the paper, divided by how
  // common its bin is in the search region when o.ratio_weights is set (Swain and Ballard's
  // ratio histogram): grey values the surroundings share pull less.
  std::vector<double> probability(offsets.size());
  for (size_t k = 0; k < offsets.size(); ++k) {
    const int bin = model.binOf(grey[k]);
    const double q = model.probability(grey[k]);
    probability[k] = o.ratio_weights ? std::min(1.0, q / std::max(1e-6, region[bin] / offsets.size())) : q;
  }
  // Mean shift with an ellipse kernel (Epanechnikov profile: flat weights inside).
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double theta = start.theta;
  double c = std::cos(theta), s = std::sin(theta);
  const double a = start.axes.x(), b = start.axes.y();
  double mass = 0.0;
  Eigen::Matrix2d moments = Eigen::Matrix2d::Zero();
  for (int it = 0; it < o.max_iterations; ++it) {
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    mass = 0.0;
    moments.setZero();
    for (size_t k = 0; k < offsets.size(); ++k) {
      const Eigen::Vector2d d = offsets[k] - centre;
      const double u = (c * d.x() + s * d.y()) / a, v = (-s * d.x() + c * d.y()) / b;
      if (u * u + v * v > 1.0) continue;
      sum += probability[k] * offsets[k];
      mass += probability[k];
      moments += probability[k] * d * d.transpose();
    }
    ++result.iterations;
    if (mass <= 0.0) break;
    const Eigen::Vector2d next = sum / mass;
    const double moved = (next - centre).norm();
    centre = next;
    double turned = 0.0;
    if (o.update_orientation) {
      // CamShift: the kernel turns to the major axis of the probability mass's second
      // moments, every iteration.
      const Eigen::Matrix2d m = moments / mass;
      const double anisotropy = std::abs(m(0, 0) - m(1, 1)) + std::abs(2.0 * m(0, 1));
      if (anisotropy > 0.05 * (m(0, 0) + m(1, 1))) {
        double t = 0.5 * std::atan2(2.0 * m(0, 1), m(0, 0) - m(1, 1));
        // Keep the axis labels: theta turns by less than 90 degrees.
        while (t - theta > M_PI / 2) t -= M_PI;
        while (t - theta < -M_PI / 2) t += M_PI;
        turned = std::abs(t - theta);
        theta = t;
        c = std::cos(theta);
        s = std::sin(theta);
      }
    }
    if (moved < o.epsilon_mm && turned < 1e-3) break;
  }
  result.weight = mass;
  if (mass <= 0.0) return result;
  result.ellipsoid.center = start.center + centre.x() * ex + centre.y() * ey;
  result.ellipsoid.theta = theta;
  return result;
}

MeanShiftResult pointCloudMeanShift(const Ellipsoid& start, const TargetModel& model,
                                    const std::vector<Eigen::Vector3f>& points, const std::vector<float>& greys,
                                    const MeanShiftOptions& o) {
  MeanShiftResult result{start, 0, 0.0};
  if (model.empty() || points.empty()) return result;
  const double sigma = o.kernel_sigma * 0.5 * (start.axes.x() + start.axes.y());
  const double limit2 = (o.kernel_truncation * sigma) * (o.kernel_truncation * sigma);
  Eigen::Vector3d c = start.center;
  double mass = 0.0;
  for (int it = 0; it < o.max_iterations; ++it) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    mass = 0.0;
    for (size_t n = 0; n < points.size(); ++n) {
      const Eigen::Vector3d s = points[n].cast<double>();
      const double d2 = (s - c).squaredNorm();
      if (d2 > limit2) continue;  // truncated Gaussian
      const double w = std::exp(-0.5 * d2 / (sigma * sigma)) * model.probability(greys[n]);
      sum += w * s;
      mass += w;
    }
    ++result.iterations;
    if (mass <= 0.0) break;
    const Eigen::Vector3d next = sum / mass;
    const double moved = (next - c).norm();
    c = next;
    if (moved < o.epsilon_mm) break;
  }
  result.weight = mass;
  if (mass > 0.0) result.ellipsoid.center = c;
  return result;
}

}  // namespace triact
