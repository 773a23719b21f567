#include "core/recognition/training.h"

#include <gtest/gtest.h>

#include "core/util/error.h"
#include "tests/recognition/scripted_task.h"

namespace triact {
namespace {

int stateNamed(const RecognitionModel& m, const std::string& name) {
  for (size_t s = 0; s < m.states.size(); ++s)
    if (m.states[s].name == name) return static_cast<int>(s);
  return -1;
}

TEST(Training, AnActionsReachIsAHighQuantileOfTheHandsDistanceFromItsLocation) {
  // The script wipes 70 mm either side of its location and fastens on a 25 mm circle, with
  // 4 mm of noise per axis.
  const RecognitionModel m = trainModel({test::scriptedSequence(4, 1, 1)}, TrainingOptions{});
  const double wipe = m.states[stateNamed(m, "wipe")].reach_mm;
  const double fasten = m.states[stateNamed(m, "fasten")].reach_mm;
  EXPECT_GT(wipe, 65.0);
  EXPECT_LT(wipe, 85.0);
  EXPECT_GT(fasten, 24.0);
  EXPECT_LT(fasten, 40.0);
  EXPECT_EQ(m.states[stateNamed(m, "transfer:wipe>fasten")].reach_mm, 0.0);  // no location of its own

  // With a ground-truth trajectory among the sequences, the reach comes from it alone: here
  // a tracked one that fastens 100 mm off its location does not widen it.
  TrainingSequence tracked = test::scriptedSequence(4, 1, 1);
  for (size_t i = 0; i < tracked.points.size(); ++i)
    if (labelAt(tracked.labels, tracked.frames[i]) == "fasten") tracked.points[i].x() += 100.0;
  TrainingSequence truth = test::scriptedSequence(4, 1, 2);
  truth.references = false;
  truth.ground_truth = true;
  const RecognitionModel both = trainModel({tracked, truth}, TrainingOptions{});
  EXPECT_LT(both.states[stateNamed(both, "fasten")].reach_mm, 40.0);
  const RecognitionModel tracked_only = trainModel({tracked}, TrainingOptions{});
  EXPECT_GT(tracked_only.states[stateNamed(tracked_only, "fasten")].reach_mm, 100.0);

  TrainingOptions bad;
  bad.reach_quantile = 0.0;
  EXPECT_THROW(trainModel({tracked}, bad), Error);
}

// Where the tracked hand was lost (TrainingSequence::lost: it followed something else), the
// labels do not tell what the track did: its windows are not learned from, and a segment
// there takes its reference from the true hand, or gives none without one; its duration
// counts either way.
TEST(Training, WhereTheHandWasLostItsWindowsAreLeftOutAndTheTrueHandGivesTheReference) {
  const TrainingSequence clean = test::scriptedSequence(4, -1, 1);
  const RecognitionModel before = trainModel({clean}, TrainingOptions{});
  const int fasten = stateNamed(before, "fasten");
  // The second fasten segment: lost, the track 500 mm off.
  const Segment* lost_segment = nullptr;
  int seen = 0;
  for (const auto& seg : clean.labels)
    if (seg.action == "fasten" && ++seen == 2) lost_segment = &seg;
  ASSERT_NE(lost_segment, nullptr);
  TrainingSequence tracked = clean;
  tracked.lost.assign(tracked.frames.size(), false);
  tracked.truth = clean.points;
  for (size_t i = 0; i < tracked.frames.size(); ++i)
    if (tracked.frames[i] >= lost_segment->begin_frame && tracked.frames[i] <= lost_segment->end_frame) {
      tracked.lost[i] = true;
      tracked.points[i].x() += 500.0;
    }
  const auto referenceOf = [&](const RecognitionModel& m) -> const ReferenceTrajectory* {
    for (const auto& r : m.references)
      if (r.begin_frame == lost_segment->begin_frame) return &r;
    return nullptr;
  };
  const RecognitionModel m = trainModel({tracked}, TrainingOptions{});
  const ReferenceTrajectory* ref = referenceOf(m);
  ASSERT_NE(ref, nullptr);
  EXPECT_EQ(ref->sequence, "scripted (ground truth)");
  EXPECT_EQ(ref->points, referenceOf(before)->points);  // the true hand's, not the track 500 mm off
  EXPECT_EQ(m.references.size(), before.references.size());
  EXPECT_DOUBLE_EQ(m.states[fasten].duration_s, before.states[fasten].duration_s);
  // The lost frames are not the hand's distance from the location either (the reach).
  EXPECT_NEAR(m.states[fasten].reach_mm, before.states[fasten].reach_mm, 5.0);
  tracked.lost.assign(tracked.frames.size(), false);
  EXPECT_GT(trainModel({tracked}, TrainingOptions{}).states[fasten].reach_mm, 400.0) << "is the test still one?";

  // Without the true hand the segment gives no reference; its duration still counts.
  for (size_t i = 0; i < tracked.frames.size(); ++i)
    tracked.lost[i] = tracked.frames[i] >= lost_segment->begin_frame && tracked.frames[i] <= lost_segment->end_frame;
  tracked.truth.clear();
  const RecognitionModel untrue = trainModel({tracked}, TrainingOptions{});
  EXPECT_EQ(referenceOf(untrue), nullptr);
  EXPECT_EQ(untrue.references.size(), before.references.size() - 1);
  EXPECT_DOUBLE_EQ(untrue.states[fasten].duration_s, before.states[fasten].duration_s);

  // Lost in every fasten frame, no window teaches the classifiers a fasten.
  for (size_t i = 0; i < tracked.frames.size(); ++i)
    tracked.lost[i] = labelAt(tracked.labels, tracked.frames[i]) == "fasten";
  tracked.truth = clean.points;
  EXPECT_THROW(trainModel({tracked}, TrainingOptions{}), Error);
}

TEST(Training, ASimulatedTrackingErrorDriftsWithTheGivenSpreadAndIsReproducible) {
  TrainingSequence truth = test::scriptedSequence(20, -1, 1);  // 2,480 frames
  truth.ground_truth = true;
  TrainingOptions o;  // 35 mm per axis, correlation 0.9, jitter 8 mm
  const TrainingSequence a = withTrackingError(truth, o, 3), b = withTrackingError(truth, o, 3),
                         c = withTrackingError(truth, o, 4);
  ASSERT_EQ(a.points.size(), truth.points.size());
  EXPECT_EQ(a.frames, truth.frames);
  EXPECT_EQ(a.labels.size(), truth.labels.size());
  EXPECT_FALSE(a.references);
  EXPECT_FALSE(a.ground_truth);
  double sq = 0.0, step_sq = 0.0, differs = 0.0;
  for (size_t i = 0; i < a.points.size(); ++i) {
    EXPECT_EQ(a.points[i], b.points[i]);
    differs += (a.points[i] - c.points[i]).norm();
    const Eigen::Vector3d e = a.points[i] - truth.points[i];
    sq += e.squaredNorm();
    if (i > 0) step_sq += (e - (a.points[i - 1] - truth.points[i - 1])).squaredNorm();
  }
  const double n = static_cast<double>(a.points.size());
  // Per axis: sqrt(35^2 + 8^2) = 35.9 mm in all ...
  EXPECT_NEAR(std::sqrt(sq / n / 3.0), 35.9, 4.0);
  // ... but from one frame to the next it changes by the innovation and the jitter only:
  // sqrt(2 (1 - 0.9) 35^2 + 2 * 8^2) = 18.9 mm per axis, not the 50 mm of independent errors.
  EXPECT_NEAR(std::sqrt(step_sq / (n - 1) / 3.0), 18.9, 2.0);
  EXPECT_GT(differs / n, 20.0);  // another seed, another error
  TrainingOptions bad = o;
  bad.noise_correlation = 1.0;  // would never forget its start, and 1.1 would grow without bound
  EXPECT_THROW(withTrackingError(truth, bad, 3), Error);
  bad = o;
  bad.noise_mm = -1.0;
  EXPECT_THROW(withTrackingError(truth, bad, 3), Error);
}

TEST(Features, TheSpatialFeaturesEndWithWhereTheWindowEnds) {
  const Task task = test::scriptedTask();
  // Two windows with the same mean: one stays at the wipe's location, one leaves it upwards
  // in its last steps after starting below it.
  Window stay, leave;
  const Eigen::Vector3d at = task.actions[1].location;
  for (int i = 0; i < 8; ++i) {
    stay.points.push_back(at);
    leave.points.push_back(at + Eigen::Vector3d(0, i < 6 ? 100.0 : -300.0, 0));
    stay.times.push_back(i / 14.0);
    leave.times.push_back(i / 14.0);
  }
  const Eigen::Vector3d up(0, -1, 0);
  const auto fs = windowFeatures(stay, task, up, FeatureSet::kSpatial);
  const auto fl = windowFeatures(leave, task, up, FeatureSet::kSpatial);
  ASSERT_EQ(static_cast<int>(fs.size()), featureCount(task, FeatureSet::kSpatial));
  ASSERT_EQ(fs.size(), 6 + task.actions.size() + 2);
  // The distance to the wipe's location from the mean is the same for both ...
  EXPECT_NEAR(fs[6 + 1], 0.0f, 1e-3);
  EXPECT_NEAR(fl[6 + 1], 0.0f, 1e-3);
  // ... but the newest position (the mean of the last two) is 300 mm above it.
  EXPECT_NEAR(fs[fs.size() - 2], 0.0f, 1e-3);
  EXPECT_NEAR(fl[fl.size() - 2], 300.0f, 1e-3);
  EXPECT_NEAR(fl.back() - fs.back(), 300.0f, 1e-3);  // its height
}

}  // namespace
}  // namespace triact
