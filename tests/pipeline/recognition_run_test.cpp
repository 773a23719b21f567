#include "core/pipeline/recognition_run.h"

#include <gtest/gtest.h>

#include "tests/support/expect_error.h"

namespace triact {
namespace {

RecognitionModel stateModel() {
  RecognitionModel m;
  m.task = Task::defaultTask();
  m.states = taskStates(m.task);
  return m;
}

int stateIndex(const RecognitionModel& m, const std::string& name) {
  for (size_t s = 0; s < m.states.size(); ++s)
    if (m.states[s].name == name) return static_cast<int>(s);
  return -1;
}

RunResults twoTracks() {
  RunResults r;
  for (int f = 0; f < 30; ++f)
    for (int id : {1, 2}) {
      TrackRecord t;
      t.frame = f;
      t.track_id = id;
      t.ellipsoid.center = Eigen::Vector3d(id * 100.0 + f, 0, 2600);
      r.tracks.push_back(t);
    }
  return r;
}

TEST(RecognitionRun, AReferenceIsTheTracksTrajectoryOverTheSegmentOfItsState) {
  const RecognitionModel m = stateModel();
  const std::vector<Segment> labels = {{0, 9, "screw1"}, {10, 19, "transfer"}, {20, 29, "screw2"}};
  const auto ref = recordReference(m, "seq", twoTracks(), 2, labels, 0);
  EXPECT_EQ(ref.state, stateIndex(m, "screw1"));
  EXPECT_TRUE(ref.recorded);
  EXPECT_EQ(ref.sequence, "seq");
  ASSERT_EQ(ref.points.size(), 10u);
  EXPECT_DOUBLE_EQ(ref.points[3].x(), 203.0);  // track 2, frame 3
  // A transfer's state comes from its neighbours.
  EXPECT_EQ(recordReference(m, "seq", twoTracks(), 1, labels, 1).state, stateIndex(m, transferStateName("screw1", "screw2")));
  EXPECT_ERROR_WITH(recordReference(m, "seq", twoTracks(), 1, {{0, 9, "unknown"}}, 0), "belongs to no state");
  EXPECT_ERROR_WITH(recordReference(m, "seq", twoTracks(), 1, {{0, 9, "transfer"}}, 0), "action before and after");
  EXPECT_ERROR_WITH(recordReference(m, "seq", twoTracks(), 7, labels, 0), "track 7 has 0 positions");
}

TEST(RecognitionRun, RetrainingKeepsTheRecordedReferencesByStateName) {
  RecognitionModel old = stateModel();
  ReferenceTrajectory cut, recorded;
  cut.state = stateIndex(old, "clean");
  recorded.state = stateIndex(old, "plug");
  recorded.recorded = true;
  recorded.name = "slow plug";
  recorded.points = {Eigen::Vector3d(1, 2, 3)};
  old.references = {cut, recorded};
  RecognitionModel fresh = stateModel();
  std::swap(fresh.states[0], fresh.states[1]);  // other indices, same names
  keepRecordedReferences(fresh, old);
  ASSERT_EQ(fresh.references.size(), 1u);
  EXPECT_EQ(fresh.references[0].name, "slow plug");
  EXPECT_EQ(fresh.states[fresh.references[0].state].name, "plug");
}

TEST(RecognitionRun, ATrackThatHasNotMovedSinceItsPreviousRowWasNotObserved) {
  RunResults r;
  const std::vector<Eigen::Vector3d> hand = {{0, 0, 2500}, {0, 0, 2500}, {0, 0.1, 2500}, {0, 0.1, 2500}};
  for (int f = 0; f < 4; ++f) {
    TrackRecord t;
    t.frame = f;
    t.track_id = 7;
    t.ellipsoid.center = hand[f];
    r.tracks.push_back(t);
    if (f == 2) {  // a track born in frame 2 was observed there
      t.track_id = 9;
      r.tracks.push_back(t);
    }
  }
  const auto by_frame = trackPositionsByFrame(r);
  ASSERT_EQ(by_frame.size(), 4u);
  const std::vector<bool> expected = {true, false, true, false};
  for (int f = 0; f < 4; ++f) {
    ASSERT_FALSE(by_frame.at(f).empty());
    EXPECT_EQ(by_frame.at(f)[0].id, 7);
    EXPECT_EQ(by_frame.at(f)[0].observed, expected[f]) << "frame " << f;
  }
  ASSERT_EQ(by_frame.at(2).size(), 2u);
  EXPECT_EQ(by_frame.at(2)[1].id, 9);
  EXPECT_TRUE(by_frame.at(2)[1].observed);
}

}  // namespace
}  // namespace triact
