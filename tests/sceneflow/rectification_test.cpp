#include "core/sceneflow/rectification.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>
#include <cmath>
#include <random>
#include <vector>

namespace triact {
namespace {

// A rig as the format allows it: distortion, mis-aligned partners, unequal focal lengths;
// cam1 at `beside` and cam2 at `under` in cam0's frame (any side, or a diagonal).
Rig realisticRig(const Eigen::Vector3d& beside = Eigen::Vector3d(150.0, 0.0, 0.0),
                 const Eigen::Vector3d& under = Eigen::Vector3d(0.0, 150.0, 0.0)) {
  Rig rig;
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int c = 0; c < 3; ++c) {
    Camera& cam = rig.cameras[c];
    cam.K << 800.0 + 4 * U(rng), 0.0, 319.5 + 3 * U(rng), 0.0, 800.0 + 4 * U(rng), 239.5 + 3 * U(rng), 0.0, 0.0, 1.0;
    cam.dist << -0.04 + 0.01 * U(rng), 0.01 * U(rng), 0.0003 * U(rng), 0.0003 * U(rng), 0.0;
    if (c > 0) cam.R = Eigen::AngleAxisd(0.005, Eigen::Vector3d(U(rng), U(rng), U(rng)).normalized()).toRotationMatrix();
  }
  rig.cameras[1].t = -rig.cameras[1].R * beside;
  rig.cameras[2].t = -rig.cameras[2].R * under;
  return rig;
}

// Every placement of the partners the format allows: right/below, left/above, diagonals.
std::vector<Rig> everyPlacement() {
  const double d = 150.0 / std::sqrt(2.0);
  return {realisticRig(),
          realisticRig(Eigen::Vector3d(-150.0, 0.0, 0.0), Eigen::Vector3d(0.0, -150.0, 0.0)),
          realisticRig(Eigen::Vector3d(d, -d * 0.8, 0.0), Eigen::Vector3d(-d * 0.6, d, 0.0)),
          realisticRig(Eigen::Vector3d(-d, d * 0.5, 0.0), Eigen::Vector3d(d * 0.4, -d, 0.0))};
}

TEST(Rectification, HorizontalAndVerticalPairsGiveRowAlignedMatches) {
  for (const Rig& rig : everyPlacement())
  for (int partner : {1, 2}) {
    const RectifiedPair pair(rig, 0, partner);
    EXPECT_EQ(pair.vertical(), partner == 2);
    EXPECT_NEAR(pair.baseline(), rig.baseline(0, partner), 0.5);
    EXPECT_NEAR(pair.focal(), 800.0, 80.0);  // no zoom into a diagonal pair's turned images
    const Eigen::Vector3d offset = rig.cam(partner).center() - rig.cam(0).center();
    EXPECT_EQ(pair.mirrored(), (partner == 1 ? offset.x() : offset.y()) < 0.0);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> lat(-500.0, 500.0), z(2000.0, 4000.0);
    for (int i = 0; i < 50; ++i) {
      const Eigen::Vector3d X(lat(rng), 0.7 * lat(rng), z(rng));
      const Eigen::Vector3d m = pair.toMatcher(X);
      // Round trip through the matcher's coordinates.
      EXPECT_LT((pair.toWorld(m.x(), m.y(), m.z()) - X).norm(), 1e-6);
      // Small rotations only: the disparity is that of the point's depth in cam0, nearly.
      EXPECT_NEAR(m.z(), pair.disparityAtDepth(X.z()), 0.02 * m.z());
    }
  }
}

TEST(Rectification, RectifiedImagesPutAPointOnTheSameRow) {
  // Render two dots where a 3D point projects, rectify, and find them on one matcher row
  // with the disparity the pair predicts: positive, whichever side the partner lies on.
  for (const Rig& rig : everyPlacement())
  for (int partner : {1, 2}) {
    const RectifiedPair pair(rig, 0, partner);
    const Eigen::Vector3d X(120.0, -80.0, 2500.0);
    cv::Mat a(480, 640, CV_8UC1, cv::Scalar(0)), b = a.clone();
    const Eigen::Vector2d pa = rig.cam(0).project(X), pb = rig.cam(partner).project(X);
    ASSERT_TRUE(rig.cam(0).inImage(pa, 10.0) && rig.cam(partner).inImage(pb, 10.0));
    // Dots at the subpixel projections (fixed point, 4 fractional bits), antialiased.
    cv::circle(a, cv::Point(cvRound(pa.x() * 16), cvRound(pa.y() * 16)), 4 * 16, cv::Scalar(255), cv::FILLED,
               cv::LINE_AA, 4);
    cv::circle(b, cv::Point(cvRound(pb.x() * 16), cvRound(pb.y() * 16)), 4 * 16, cv::Scalar(255), cv::FILLED,
               cv::LINE_AA, 4);
    cv::Mat left, right;
    pair.rectify(a, b, &left, &right);
    EXPECT_EQ(left.size(), pair.matchSize());
    const cv::Moments ml = cv::moments(left, false), mr = cv::moments(right, false);
    const double ul = ml.m10 / ml.m00, vl = ml.m01 / ml.m00, ur = mr.m10 / mr.m00, vr = mr.m01 / mr.m00;
    const Eigen::Vector3d expected = pair.toMatcher(X);
    EXPECT_NEAR(vl, vr, 0.25) << "partner " << partner;  // same row
    EXPECT_NEAR(ul - ur, expected.z(), 0.25);          // the predicted disparity
    EXPECT_GT(ul - ur, 0.0);
    EXPECT_NEAR(ul, expected.x(), 0.25);
  }
}

TEST(Rectification, PartnerAtTheSameCentreIsRefused) {
  Rig rig = realisticRig();
  rig.cameras[1].t.setZero();
  EXPECT_ANY_THROW(RectifiedPair(rig, 0, 1));
}

TEST(Rectification, PartnerWithAnotherImageSize) {
  // cam1 with twice the resolution (and focal length): the rectified pair has cam0's size.
  Rig rig = realisticRig();
  Camera& c1 = rig.cameras[1];
  c1.width = 1280;
  c1.height = 960;
  c1.K(0, 0) *= 2;
  c1.K(1, 1) *= 2;
  c1.K(0, 2) = c1.K(0, 2) * 2 + 0.5;
  c1.K(1, 2) = c1.K(1, 2) * 2 + 0.5;
  const RectifiedPair pair(rig, 0, 1);
  EXPECT_EQ(pair.matchSize(), cv::Size(640, 480));
  const Eigen::Vector3d X(-90.0, 60.0, 2800.0);
  cv::Mat a(480, 640, CV_8UC1, cv::Scalar(0)), b(960, 1280, CV_8UC1, cv::Scalar(0));
  const Eigen::Vector2d pa = rig.cam(0).project(X), pb = rig.cam(1).project(X);
  cv::circle(a, cv::Point(cvRound(pa.x() * 16), cvRound(pa.y() * 16)), 4 * 16, cv::Scalar(255), cv::FILLED, cv::LINE_AA, 4);
  cv::circle(b, cv::Point(cvRound(pb.x() * 16), cvRound(pb.y() * 16)), 8 * 16, cv::Scalar(255), cv::FILLED, cv::LINE_AA, 4);
  cv::Mat left, right;
  pair.rectify(a, b, &left, &right);
  const cv::Moments ml = cv::moments(left, false), mr = cv::moments(right, false);
  const Eigen::Vector3d expected = pair.toMatcher(X);
  EXPECT_NEAR(ml.m01 / ml.m00, mr.m01 / mr.m00, 0.3);
  EXPECT_NEAR(ml.m10 / ml.m00 - mr.m10 / mr.m00, expected.z(), 0.3);
}

}  // namespace
}  // namespace triact
