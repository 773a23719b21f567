#include "tests/support/tiny_sequence.h"
#include "core/tracking/tracker.h"

#include <gtest/gtest.h>

namespace triact {
namespace {

using test::idealRig;

SceneFlowFrame frameWithObjects(int frame, const std::vector<Eigen::Vector3d>& centres) {
  SceneFlowFrame f;
  f.frame = frame;
  f.has_velocity = true;
  for (const auto& c : centres) {
    SceneObject o;
    o.ellipsoid.center = c;
    o.ellipsoid.axes = Eigen::Vector3d(60, 40, 30);
    f.objects.push_back(o);
  }
  return f;
}

TEST(Tracker, ClustersStartTracksAndAStaticTrackIsDeletedAfterFiveSteps) {
  Tracker tracker(idealRig(), TrackerOptions{});
  const auto images = test::uniformImages(128);
  TrackerFrame f = tracker.step(frameWithObjects(0, {{0, 0, 2500}, {400, 0, 2500}}), images);
  ASSERT_EQ(f.born.size(), 2u);
  // Nothing moves: uniform images, no moving points. Deleted after more than 5 static steps.
  int deleted_at = -1;
  for (int step = 1; step <= 8 && deleted_at < 0; ++step) {
    f = tracker.step(frameWithObjects(step, {}), images);
    if (!f.deleted.empty()) deleted_at = step;
  }
  EXPECT_EQ(deleted_at, 6);
  EXPECT_TRUE(tracker.tracks().empty());
}

TEST(Tracker, DuplicatesMergeAndExplainedClustersStartNoTrack) {
  Tracker tracker(idealRig(), TrackerOptions{});
  const auto images = test::uniformImages(128);
  TrackerFrame f = tracker.step(frameWithObjects(0, {{0, 0, 2500}}), images);
  ASSERT_EQ(f.born.size(), 1u);
  f = tracker.step(frameWithObjects(1, {{20, 10, 2500}}), images);  // the same object again
  EXPECT_TRUE(f.born.empty());
  EXPECT_EQ(tracker.tracks().size(), 1u);
}

TEST(Tracker, HandIsChosenByThePointAndReinitialisedWhenLost) {
  TrackerOptions o;
  o.max_static_steps = 1;
  Tracker tracker(idealRig(), o);
  tracker.setHandSeed(Eigen::Vector3d(410, 0, 2500));
  const auto images = test::uniformImages(128);
  TrackerFrame f = tracker.step(frameWithObjects(0, {{0, 0, 2500}, {400, 0, 2500}}), images);
  ASSERT_GE(f.hand_track, 0);
  int hand_id = f.hand_track;
  for (const auto& t : f.tracks) {
    if (t.id == hand_id) {
      EXPECT_NEAR(t.ellipsoid.center.x(), 400.0, 1e-9);
    }
  }
  EXPECT_FALSE(f.hand_reinitialised);
  ASSERT_TRUE(f.hand.has_value());
  EXPECT_NEAR((*f.hand - Eigen::Vector3d(400, 0, 2500)).norm(), o.wrist_offset_mm, 1e-6);
  // The hand's track stands still and is deleted; a new object appears nearby: the hand is
  // re-initialised with the track nearest its last position.
  for (int step = 1; step < 4; ++step) f = tracker.step(frameWithObjects(step, {}), images);
  f = tracker.step(frameWithObjects(4, {{480, 60, 2500}, {-300, 0, 2500}}), images);
  ASSERT_GE(f.hand_track, 0);
  EXPECT_NE(f.hand_track, hand_id);
  EXPECT_TRUE(f.hand_reinitialised);
  for (const auto& t : f.tracks) {
    if (t.id == f.hand_track) {
      EXPECT_NEAR(t.ellipsoid.center.x(), 480.0, 1e-9);
    }
  }
}

}  // namespace
}  // namespace triact
