#include "core/sceneflow/rectification.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgproc.hpp>

#include "core/util/error.h"

namespace triact {

RectifiedPair::RectifiedPair(const Rig& rig, int a, int b) : a_(a), b_(b), cam_a_(rig.cam(a)) {
  const Camera& ca = rig.cam(a);
  const Camera& cb = rig.cam(b);
  // The rectified pair has the reference camera's size; the partner may have another size
  // (the format allows it): its map samples its own image through its own K.
  size_ = cv::Size(ca.width, ca.height);
  // Relative pose a -> b: x_b = R x_a + T.
  const Eigen::Matrix3d R = cb.R * ca.R.transpose();
  const Eigen::Vector3d T = cb.t - R * ca.t;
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
  vertical_ = std::abs(P2.at<double>(1, 3)) > std::abs(P2.at<double>(0, 3));
  f_ = P1.at<double>(0, 0);
  cx_ = P1.at<double>(0, 2);
  cy_ = P1.at<double>(1, 2);
  baseline_ = std::abs((vertical_ ? P2.at<double>(1, 3) : P2.at<double>(0, 3)) / P2.at<double>(0, 0));
  // The partner must lie right of (or below) the reference for positive disparities.
  const double along = vertical_ ? P2.at<double>(1, 3) : P2.at<double>(0, 3);
  if (along > 0)
    throw Error("stereo: cam" + std::to_string(b) + " is not to the right of / below cam" + std::to_string(a) +
                "; swap the pair");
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
}

Eigen::Vector3d RectifiedPair::toWorld(double u, double v, double d) const {
  // Matcher pixel -> rectified pixel (x, y) of camera a.
  const double x = vertical_ ? v : u, y = vertical_ ? u : v;
  const double z = f_ * baseline_ / d;
  const Eigen::Vector3d rect((x - cx_) * z / f_, (y - cy_) * z / f_, z);
  return cam_a_.toWorld(rect_from_a_.transpose() * rect);
}

Eigen::Vector3d RectifiedPair::toMatcher(const Eigen::Vector3d& world) const {
  const Eigen::Vector3d rect = rect_from_a_ * cam_a_.toCamera(world);
  const double x = f_ * rect.x() / rect.z() + cx_, y = f_ * rect.y() / rect.z() + cy_;
  const double d = f_ * baseline_ / rect.z();
  return vertical_ ? Eigen::Vector3d(y, x, d) : Eigen::Vector3d(x, y, d);
}

}  // namespace triact
