// Stage 1 and the up estimate on every rig the format allows: partners on either side, the
// rig rolled or upside down.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "core/geometry/up_estimate.h"
#include "core/sceneflow/stereo.h"
#include "core/synth/generator.h"

namespace triact {
namespace {

constexpr double kPi = 3.14159265358979323846;

double degreesBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180.0 / kPi;
}

synth::SynthOptions scene(int viewpoint, double roll_deg, bool left = false, bool above = false) {
  synth::SynthOptions o;
  o.frames = 3;
  o.viewpoint = viewpoint;
  o.roll_deg = roll_deg;
  o.partner_left = left;
  o.partner_above = above;
  return o;
}

std::vector<Eigen::Vector3d> stereoPoints(const synth::SyntheticSequence& seq) {
  const TrinocularStereo stereo(seq.rig(), StereoOptions{});
  std::vector<Eigen::Vector3d> points;
  for (const auto& p : stereo.compute(seq.render(0).images).points) points.push_back(p.world.cast<double>());
  return points;
}

// The share of stereo points within 2 % of the true depth of cam0, and their number.
std::pair<double, size_t> depthAgreement(const synth::SyntheticSequence& seq) {
  const synth::FrameTriple ft = seq.render(0);
  const TrinocularStereo stereo(seq.rig(), StereoOptions{});
  const StereoResult r = stereo.compute(ft.images);
  size_t good = 0, scored = 0;
  for (const auto& p : r.points) {
    const cv::Point px(cvRound(p.pixel.x), cvRound(p.pixel.y));
    const float truth = ft.depth[0].at<float>(px);
    if (!(truth > 0.0f)) continue;
    ++scored;
    good += std::abs(p.depth - truth) < 0.02f * truth;
  }
  return {scored ? static_cast<double>(good) / static_cast<double>(scored) : 0.0, r.points.size()};
}

TEST(Mounting, StereoGivesTheSameDepthsWithThePartnersOnTheOtherSidesAndUpsideDown) {
  const auto upright = depthAgreement(synth::SyntheticSequence(scene(0, 0.0)));
  ASSERT_GT(upright.first, 0.8);
  for (const auto& o : {scene(0, 0.0, true, false), scene(0, 0.0, false, true), scene(0, 0.0, true, true),
                        scene(0, 180.0), scene(0, 90.0, true, true)}) {
    const auto other = depthAgreement(synth::SyntheticSequence(o));
    SCOPED_TRACE("left " + std::to_string(o.partner_left) + " above " + std::to_string(o.partner_above) + " roll " +
                 std::to_string(o.roll_deg));
    EXPECT_NEAR(other.first, upright.first, 0.03);
    EXPECT_NEAR(static_cast<double>(other.second), static_cast<double>(upright.second), 0.08 * upright.second);
  }
}

TEST(Mounting, MirroredPartnersGiveCam0TheSameDepthsPointByPoint) {
  // cam0 is the same camera in both rigs: the same cells, nearly the same depths.
  const synth::SyntheticSequence a(scene(0, 0.0)), b(scene(0, 0.0, true, true));
  const synth::FrameTriple fa = a.render(0), fb = b.render(0);
  ASSERT_EQ(cv::norm(fa.images[0], fb.images[0], cv::NORM_INF), 0.0);
  const TrinocularStereo sa(a.rig(), StereoOptions{}), sb(b.rig(), StereoOptions{});
  const StereoResult ra = sa.compute(fa.images), rb = sb.compute(fb.images);
  std::map<std::pair<int, int>, float> depth_a;
  for (const auto& p : ra.points) depth_a[{cvRound(p.pixel.x), cvRound(p.pixel.y)}] = p.depth;
  std::vector<double> differences;
  for (const auto& p : rb.points) {
    const auto it = depth_a.find({cvRound(p.pixel.x), cvRound(p.pixel.y)});
    if (it != depth_a.end()) differences.push_back(std::abs(p.depth - it->second) / it->second);
  }
  ASSERT_GT(differences.size(), 0.7 * ra.points.size());
  std::nth_element(differences.begin(), differences.begin() + differences.size() / 2, differences.end());
  EXPECT_LT(differences[differences.size() / 2], 0.01);
}

TEST(Mounting, UpIsEstimatedFromTheSceneHoweverTheRigIsMounted) {
  // Either right (to 10 degrees, the image's turn to 4) or none, never wrong; none in at most
  // 4 of the 16 (then cam0's image up is used, and `triact info` says so).
  int estimated = 0;
  for (int viewpoint : {0, 301, 305, 310})
    for (double roll : {0.0, 180.0, 90.0, -35.0}) {
      const synth::SyntheticSequence seq(scene(viewpoint, roll));
      const Camera& cam0 = seq.rig().cam(0);
      const auto estimate = estimateUp(stereoPoints(seq), cam0, cam0.fx() * 150.0);
      SCOPED_TRACE("viewpoint " + std::to_string(viewpoint) + " roll " + std::to_string(roll));
      EXPECT_NEAR(uprightRoll(cam0, seq.up()) * 180.0 / kPi, std::remainder(roll, 360.0), 1e-6);
      if (!estimate) continue;
      ++estimated;
      EXPECT_LT(degreesBetween(estimate->up, seq.up()), 10.0);
      const double roll_error = std::remainder(uprightRoll(cam0, estimate->up) - uprightRoll(cam0, seq.up()), 2.0 * kPi);
      EXPECT_LT(std::abs(roll_error) * 180.0 / kPi, 4.0);
    }
  EXPECT_GE(estimated, 12);
}

TEST(Mounting, NoPlanesNoEstimate) {
  std::vector<Eigen::Vector3d> cloud;
  for (int i = 0; i < 300; ++i) cloud.emplace_back(std::sin(i * 1.7) * 500, std::cos(i * 2.3) * 500, 2000 + std::sin(i * 0.37) * 500);
  EXPECT_FALSE(estimateUp(cloud, Camera{}, 800.0 * 150.0));
  EXPECT_FALSE(estimateUp({}, Camera{}, 800.0 * 150.0));
}

}  // namespace
}  // namespace triact
