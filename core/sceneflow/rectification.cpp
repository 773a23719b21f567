#include "core/sceneflow/rectification.h"

#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgproc.hpp>

#include "core/util/error.h"

namespace triact {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kMaxTurnRad = 2.0 * kPi / 180.0;  // rectified images turned more than this: diagonal
}  // namespace

RectifiedPair::RectifiedPair(const Rig& rig, int a, int b) : a_(a), b_(b), cam_a_(rig.cam(a)) {
  const Camera& ca = rig.cam(a);
  const Camera& cb = rig.cam(b);
  // The rectified pair has the reference camera's size; the partner may have another size
  // (the format allows it): its map samples its own image through its own K.
  size_ = cv::Size(ca.width, ca.height);
  // Relative pose a -> b: x_b = R x_a + T.
  const Eigen::Matrix3d R = cb.R * ca.R.transpose();
  const Eigen::Vector3d T = cb.t - R * ca.t;
  if (!(T.norm() > 1e-6))
    throw Error("stereo: cam" + std::to_string(a) + " and cam" + std::to_string(b) +
                " have the same optical centre (no baseline)");
  cv::Mat Ka, Kb, Rm, Tm, da(1, 5, CV_64F), db(1, 5, CV_64F);
  cv::eigen2cv(ca.K, Ka);
  cv::eigen2cv(cb.K, Kb);
  cv::eigen2cv(R, Rm);
  cv::eigen2cv(T, Tm);
  for (int i = 0; i < 5; ++i) da.at<double>(i) = ca.dist[i], db.at<double>(i) = cb.dist[i];
  cv::Mat R1, R2, P1, P2, Q;
  // stereoRectify takes one image size: it sees the partner through intrinsics scaled to
  // the reference's size (same field of view); its map still samples its own image.
  cv::Mat Kb_scaled = Kb.clone();
  Kb_scaled.row(0) *= static_cast<double>(ca.width) / cb.width;
  Kb_scaled.row(1) *= static_cast<double>(ca.height) / cb.height;
  // Zero disparity at infinity; alpha 0 keeps only valid pixels (no black borders).
  cv::stereoRectify(Ka, da, Kb_scaled, db, size_, Rm, Tm, R1, R2, P1, P2, Q, cv::CALIB_ZERO_DISPARITY, 0.0, size_);
  // A diagonal partner turns the rectified images in their plane; cropping them to valid
  // pixels would zoom in and lose most of the view. Instead they get the size that holds the
  // whole turned image, at about the reference's focal length (black borders).
  const double turn = std::atan2(R1.at<double>(1, 0), R1.at<double>(0, 0));
  if (std::abs(std::remainder(turn, kPi / 2.0)) > kMaxTurnRad) {
    const double c = std::abs(std::cos(turn)), s = std::abs(std::sin(turn));
    size_ = cv::Size(static_cast<int>(std::ceil(ca.width * c + ca.height * s)),
                     static_cast<int>(std::ceil(ca.width * s + ca.height * c)));
    cv::stereoRectify(Ka, da, Kb_scaled, db, cv::Size(ca.width, ca.height), Rm, Tm, R1, R2, P1, P2, Q,
                      cv::CALIB_ZERO_DISPARITY, 1.0, size_);
  }
  vertical_ = std::abs(P2.at<double>(1, 3)) > std::abs(P2.at<double>(0, 3));
  f_ = P1.at<double>(0, 0);
  cx_ = P1.at<double>(0, 2);
  cy_ = P1.at<double>(1, 2);
  baseline_ = std::abs((vertical_ ? P2.at<double>(1, 3) : P2.at<double>(0, 3)) / P2.at<double>(0, 0));
  // A partner right of (below) the reference has P2's translation negative; on the other side
  // the pair is mirrored, so that the matcher's disparities stay positive.
  mirrored_ = (vertical_ ? P2.at<double>(1, 3) : P2.at<double>(0, 3)) > 0.0;
  cv::cv2eigen(R1, rect_from_a_);
  cv::initUndistortRectifyMap(Ka, da, R1, P1, size_, CV_16SC2, map_a1_, map_a2_);
  cv::initUndistortRectifyMap(Kb, db, R2, P2, size_, CV_16SC2, map_b1_, map_b2_);
}

void RectifiedPair::rectify(const cv::Mat& image_a, const cv::Mat& image_b, cv::Mat* left, cv::Mat* right) const {
  cv::Mat ra, rb;
  cv::remap(image_a, ra, map_a1_, map_a2_, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
  cv::remap(image_b, rb, map_b1_, map_b2_, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
  if (vertical_) {
    cv::transpose(ra, *left);
    cv::transpose(rb, *right);
  } else {
    *left = ra;
    *right = rb;
  }
  if (mirrored_) {
    cv::flip(*left, *left, 1);
    cv::flip(*right, *right, 1);
  }
}

Eigen::Vector3d RectifiedPair::toWorld(double u, double v, double d) const {
  // Matcher pixel -> rectified pixel (x, y) of camera a.
  if (mirrored_) u = matchSize().width - 1 - u;
  const double x = vertical_ ? v : u, y = vertical_ ? u : v;
  const double z = f_ * baseline_ / d;
  const Eigen::Vector3d rect((x - cx_) * z / f_, (y - cy_) * z / f_, z);
  return cam_a_.toWorld(rect_from_a_.transpose() * rect);
}

Eigen::Vector3d RectifiedPair::toMatcher(const Eigen::Vector3d& world) const {
  const Eigen::Vector3d rect = rect_from_a_ * cam_a_.toCamera(world);
  const double x = f_ * rect.x() / rect.z() + cx_, y = f_ * rect.y() / rect.z() + cy_;
  const double d = f_ * baseline_ / rect.z();
  Eigen::Vector3d m = vertical_ ? Eigen::Vector3d(y, x, d) : Eigen::Vector3d(x, y, d);
  if (mirrored_) m.x() = matchSize().width - 1 - m.x();
  return m;
}

}  // namespace triact
