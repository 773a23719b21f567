#include "core/pipeline/recognition_run.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/io/run_results.h"
#include "core/io/sequence.h"
#include "tests/support/expect_error.h"
#include "tests/support/temp_dir.h"
#include "tests/support/tiny_sequence.h"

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

// With ground truth and a distance, a frame whose wrist estimate lies farther than that from
// the true wrist is lost, and carries the true palm; without either, none is.
TEST(RecognitionRun, ATrainingSequenceMarksTheFramesWhereTheRunLostTheHand) {
  test::TempDir dir;
  const std::string path = test::writeTinySequence(dir.file("seq"));  // frames 0-4, with ground truth
  const auto seq = Sequence::open(path);
  RunResults r;
  for (int f = 0; f < 5; ++f) {
    const HandGroundTruth& g = seq->groundTruth().at(f);
    const double off = f == 2 ? 200.0 : 20.0;  // lost in frame 2 alone
    r.hand.push_back({f, 1, g.wrist + Eigen::Vector3d(off, 0, 0), false});
    TrackRecord t;
    t.frame = f;
    t.track_id = 1;
    t.ellipsoid.center = g.wrist;
    r.tracks.push_back(t);
  }
  const std::string results = dir.file("seq/triact");
  std::filesystem::create_directories(results);
  writeTracksCsv(results + "/tracks.csv", r.tracks);
  writeHandCsv(results + "/hand.csv", r.hand);
  const TrainingSequence t = trainingSequence(*seq, results, 8, 150.0);
  EXPECT_EQ(t.lost, (std::vector<bool>{false, false, true, false, false}));
  ASSERT_EQ(t.truth.size(), 5u);
  EXPECT_TRUE(t.truth[2].isApprox(truePalm(seq->groundTruth().at(2))));
  EXPECT_TRUE(trainingSequence(*seq, results, 8, 0.0).lost.empty());
  EXPECT_EQ(trainingSequence(*seq, results, 8, 250.0).lost, std::vector<bool>(5, false));
}

TEST(RecognitionRun, TheTrueHandReplacesTheHandsTrackAndEstimateOnly) {
  test::TempDir dir;
  const std::string path = test::writeTinySequence(dir.file("seq"));  // frames 0-4, with ground truth
  const auto seq = Sequence::open(path);
  // The hand is track 7 in frames 0-2 and track 8 in frame 3 (re-initialised); frame 4 has none.
  RunResults r;
  for (int f = 0; f < 5; ++f)
    for (int id : {3, 7, 8}) {
      TrackRecord t;
      t.frame = f;
      t.track_id = id;
      t.ellipsoid.center = Eigen::Vector3d(id, f, 2000);
      r.tracks.push_back(t);
    }
  for (int f = 0; f < 4; ++f) r.hand.push_back({f, f < 3 ? 7 : 8, Eigen::Vector3d(1, 2, 3), f == 3});
  const RunResults t = withTrueHand(*seq, r);
  ASSERT_EQ(t.tracks.size(), r.tracks.size());
  ASSERT_EQ(t.hand.size(), r.hand.size());
  for (const auto& h : t.hand) {
    const HandGroundTruth& g = seq->groundTruth().at(h.frame);
    EXPECT_TRUE(h.wrist.isApprox(g.wrist)) << "frame " << h.frame;
  }
  EXPECT_TRUE(t.hand[3].reinit);
  for (const auto& h : t.hand) EXPECT_EQ(h.track_id, 7) << "frame " << h.frame;  // one true hand
  for (size_t i = 0; i < t.tracks.size(); ++i) {
    const TrackRecord& a = r.tracks[i];
    const TrackRecord& b = t.tracks[i];
    const bool hand = a.frame < 4 && a.track_id == (a.frame < 3 ? 7 : 8);
    const HandGroundTruth& g = seq->groundTruth().at(a.frame);
    if (hand) {
      EXPECT_TRUE(b.ellipsoid.center.isApprox(g.wrist + 0.42 * (g.fingertip - g.wrist)))
          << a.frame << " " << a.track_id;
      EXPECT_EQ(b.track_id, 7) << a.frame << " " << a.track_id;
    } else {
      EXPECT_EQ(b.ellipsoid.center, a.ellipsoid.center) << a.frame << " " << a.track_id;
      // Frame 3: track 7, no longer the hand, takes an id no track has; the others keep theirs.
      EXPECT_EQ(b.track_id, a.frame == 3 && a.track_id == 7 ? 9 : a.track_id) << a.frame << " " << a.track_id;
    }
  }
  // Without ground truth there is no true hand.
  std::filesystem::remove(path + "/groundtruth.csv");
  const auto bare = Sequence::open(path);
  EXPECT_ERROR_WITH(withTrueHand(*bare, r), "ground-truth", "groundtruth.csv");
}

}  // namespace
}  // namespace triact
