#include "core/synth/scene.h"

#include <gtest/gtest.h>

#include "core/io/task.h"

namespace triact::synth {
namespace {

TEST(Scene, ViewpointZeroReproducesTheDefaultTask) {
  const Workcell w = buildWorkcell(1);
  Eigen::Matrix3d R;
  Eigen::Vector3d C;
  cam0Pose(viewpointParams(0), &R, &C);
  for (const auto& a : Task::defaultTask().actions) {
    const Eigen::Vector3d world = R * (w.locations.at(a.name) - C);
    EXPECT_LT((world - a.location).norm(), 1e-6) << a.name;
    // The locations lie on the workpiece, above the bench top (900 mm) and within reach.
    EXPECT_GT(w.locations.at(a.name).z(), 900.0);
    EXPECT_LT(w.locations.at(a.name).z(), 1200.0);
  }
}

TEST(Scene, CameraPoseLooksAtTheWorkcellFromTheViewpoint) {
  for (int id : {0, 1, 2, 3, 7, 42}) {
    const Viewpoint vp = viewpointParams(id);
    EXPECT_GE(vp.distance_mm, 2200.0);
    EXPECT_LE(vp.distance_mm, 3300.0);
    EXPECT_LE(std::abs(vp.yaw_deg), 30.0);
    Eigen::Matrix3d R;
    Eigen::Vector3d C;
    cam0Pose(vp, &R, &C);
    EXPECT_LT((R * R.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    const Eigen::Vector3d L = R * (lookAtPoint() - C);
    EXPECT_NEAR(L.x(), 0.0, 1e-9);  // on the optical axis
    EXPECT_NEAR(L.y(), 0.0, 1e-9);
    EXPECT_NEAR(L.z(), vp.distance_mm, 1e-9);
    EXPECT_GT(C.z(), lookAtPoint().z());  // looking down
  }
}

TEST(Scene, TwoLinkIkKeepsTheArmJoined) {
  const Eigen::Vector3d shoulder(0, 0, 1500);
  for (const Eigen::Vector3d& target : {Eigen::Vector3d(-100, -300, 1100), Eigen::Vector3d(0, -2000, 1500),
                                        Eigen::Vector3d(10, 0, 1490)}) {
    Eigen::Vector3d elbow;
    const Eigen::Vector3d wrist = solveArm(shoulder, target, 300, 260, {-0.5, 0.3, -1.0}, &elbow);
    EXPECT_NEAR((elbow - shoulder).norm(), 300.0, 1e-6);
    EXPECT_NEAR((wrist - elbow).norm(), 260.0, 1e-6);
    if ((target - shoulder).norm() < 559.0 && (target - shoulder).norm() > 41.0) {
      EXPECT_LT((wrist - target).norm(), 1e-6);
    }
  }
}

TEST(Scene, PersonsDifferAndHandsAreReal) {
  for (int id = 0; id < 20; ++id) {
    const PersonParams p = personParams(id);
    EXPECT_GE(p.palm_offset_mm, 60.0);
    EXPECT_LE(p.palm_offset_mm, 90.0);
  }
  EXPECT_NE(personParams(1).speed, personParams(2).speed);
  EXPECT_EQ(personParams(3).clothing.albedo, personParams(3).clothing.albedo);
}

}  // namespace
}  // namespace triact::synth
