// trackingEvents on hand-made results: each kind of event where the results have one, and
// none where they do not.

#include "core/eval/tracking_events.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/util/error.h"

namespace triact {
namespace {

// Ten frames, the hand holding still at (0,0,1000) on track 1 and on the ground truth (seen:
// its depth re-measured, 0.1 mm apart); track 1 in every frame, track 2 (far from the hand) in
// every frame.
struct Fixture {
  RunResults results;
  GroundTruth gt;
  Fixture() {
    for (int f = 0; f < 10; ++f) {
      HandRecord h;
      h.frame = f;
      h.track_id = 1;
      h.wrist = {0, 0, 1000 + 0.1 * (f % 2)};
      results.hand.push_back(h);
      gt[f].wrist = h.wrist;
      addTrack(f, 1, {0, 0, 1000});
      addTrack(f, 2, {1000, 0, 1000});
    }
  }
  void addTrack(int frame, int id, const Eigen::Vector3d& centre) {
    TrackRecord t;
    t.frame = frame;
    t.track_id = id;
    t.ellipsoid.center = centre;
    results.tracks.push_back(t);
    std::stable_sort(results.tracks.begin(), results.tracks.end(),
                     [](const TrackRecord& a, const TrackRecord& b) { return a.frame < b.frame; });
  }
};

std::vector<TrackingEvent> ofKind(const std::vector<TrackingEvent>& events, TrackingEventKind kind) {
  std::vector<TrackingEvent> out;
  std::copy_if(events.begin(), events.end(), std::back_inserter(out), [&](const auto& e) { return e.kind == kind; });
  return out;
}

TEST(TrackingEventsTest, AStillHandOnTheTruthHasNoEvents) {
  Fixture f;
  EXPECT_TRUE(trackingEvents(f.results, f.gt).empty());
}

TEST(TrackingEventsTest, ARunOfLargeErrorsIsOneEventAtItsFirstFrame) {
  Fixture f;
  // Frames 3-5 off by 150 mm (the hand stays, the truth moves), frame 8 by 120 mm, frame 1
  // by 90 mm (under the threshold).
  for (int frame : {3, 4, 5}) f.gt[frame].wrist.x() += 150;
  f.gt[8].wrist.x() += 120;
  f.gt[1].wrist.x() += 90;
  const auto events = trackingEvents(f.results, f.gt);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].frame, 3);
  EXPECT_EQ(events[0].kind, TrackingEventKind::kHandError);
  EXPECT_EQ(events[0].text, "hand error above 100 mm for 3 frames (max 150 mm)");
  EXPECT_EQ(events[1].frame, 8);
  EXPECT_EQ(events[1].kind, TrackingEventKind::kHandError);
  // A frame without a ground-truth wrist has no error.
  f.gt[8].wrist = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(trackingEvents(f.results, f.gt).size(), 1u);
  // The threshold is an option.
  TrackingEventOptions options;
  options.error_threshold_mm = 80;
  EXPECT_EQ(ofKind(trackingEvents(f.results, f.gt, options), TrackingEventKind::kHandError).size(), 2u);
}

TEST(TrackingEventsTest, AnErrorRunSaysWhereAlongTheArmTheEstimatesLay) {
  Fixture f;
  // Frames 3-5: the true wrist 150 mm along -x, its forearm going up along +x and its hand
  // bent down (+y): the estimate, at the origin, lies 150 mm up the forearm in frames 3 and
  // 4; frame 5 has no forearm point and does not count.
  for (int frame : {3, 4, 5}) {
    HandGroundTruth& g = f.gt[frame];
    g.wrist.x() -= 150;
    if (frame == 5) continue;
    g.forearm = g.wrist + Eigen::Vector3d(170, 0, 0);
    g.fingertip = g.wrist + Eigen::Vector3d(0, 180, 0);
  }
  f.gt[4].fingertip = f.gt[4].wrist + Eigen::Vector3d(-180, 0, 0);  // a straight hand: 150 mm back from it
  const auto events = ofKind(trackingEvents(f.results, f.gt), TrackingEventKind::kHandError);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].text,
            "hand error above 100 mm for 3 frames (max 150 mm; on average 150 mm up the forearm, -75 mm towards the "
            "fingertip)");
}

TEST(TrackingEventsTest, AHandHeldWhereItWasForThreeFramesIsUnseen) {
  Fixture f;
  // Held over frames 2-5 (4 estimates like frame 1's), and over 7-8 (2: too short).
  for (int frame : {2, 3, 4, 5}) f.results.hand[frame].wrist = f.results.hand[1].wrist;
  for (int frame : {7, 8}) f.results.hand[frame].wrist = f.results.hand[6].wrist;
  auto unseen = ofKind(trackingEvents(f.results, f.gt), TrackingEventKind::kHandUnseen);
  ASSERT_EQ(unseen.size(), 1u);
  EXPECT_EQ(unseen[0].frame, 2);
  EXPECT_EQ(unseen[0].text, "hand unseen for 4 frames (held where it was last seen)");
  // Held to the end of the run: the event is there too; a new track is no hold.
  for (int frame : {7, 8, 9}) f.results.hand[frame].wrist = f.results.hand[6].wrist;
  unseen = ofKind(trackingEvents(f.results, f.gt), TrackingEventKind::kHandUnseen);
  ASSERT_EQ(unseen.size(), 2u);
  EXPECT_EQ(unseen[1].frame, 7);
  f.results.hand[8].track_id = 5;
  unseen = ofKind(trackingEvents(f.results, f.gt), TrackingEventKind::kHandUnseen);
  EXPECT_EQ(unseen.size(), 1u);
}

TEST(TrackingEventsTest, AReinitialisationIsAnEvent) {
  Fixture f;
  f.results.hand[6].reinit = true;
  const auto events = trackingEvents(f.results, f.gt);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].frame, 6);
  EXPECT_EQ(events[0].kind, TrackingEventKind::kReinit);
  EXPECT_EQ(events[0].text, "hand re-initialised on track 1");
}

TEST(TrackingEventsTest, AJumpOfMoreThan80mmIsAnEventAtTheLaterFrame) {
  Fixture f;
  // The hand (and the truth, so no error) steps by 60 mm at frame 2 and by 90 mm at frame 7.
  for (int frame = 2; frame < 10; ++frame) f.results.hand[frame].wrist.x() += 60;
  for (int frame = 7; frame < 10; ++frame) f.results.hand[frame].wrist.x() += 90;
  for (const auto& h : f.results.hand) f.gt[h.frame].wrist = h.wrist;
  const auto events = trackingEvents(f.results, f.gt);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].frame, 7);
  EXPECT_EQ(events[0].kind, TrackingEventKind::kJump);
  EXPECT_EQ(events[0].text, "hand jumped 90 mm since frame 6");
}

TEST(TrackingEventsTest, TracksBornOrDeletedNearTheHandAreEvents) {
  Fixture f;
  // Track 3 near the hand in frames 2-5; track 4 far from it in frames 3-6; track 5 near it
  // from frame 7 to the end (born, never deleted).
  for (int frame = 2; frame <= 5; ++frame) f.addTrack(frame, 3, {100, 0, 1000});
  for (int frame = 3; frame <= 6; ++frame) f.addTrack(frame, 4, {0, 400, 1000});
  for (int frame = 7; frame < 10; ++frame) f.addTrack(frame, 5, {0, 0, 1120});
  const auto events = trackingEvents(f.results, f.gt);
  ASSERT_EQ(events.size(), 3u);
  EXPECT_EQ(events[0].frame, 2);
  EXPECT_EQ(events[0].kind, TrackingEventKind::kTrackBorn);
  EXPECT_EQ(events[0].text, "track 3 born 100 mm from the hand");
  EXPECT_EQ(events[1].frame, 5);
  EXPECT_EQ(events[1].kind, TrackingEventKind::kTrackDeleted);
  EXPECT_EQ(events[2].frame, 7);
  EXPECT_EQ(events[2].kind, TrackingEventKind::kTrackBorn);
}

TEST(TrackingEventsTest, EventsAreByFrameAndEveryKindHasAName) {
  Fixture f;
  f.results.hand[4].reinit = true;
  f.gt[4].wrist.x() += 200;
  f.results.hand[2].wrist.y() += 100;  // a jump at 2, one back at 3; error 100 mm: not above
  const auto events = trackingEvents(f.results, f.gt);
  ASSERT_EQ(events.size(), 4u);
  EXPECT_TRUE(std::is_sorted(events.begin(), events.end(),
                             [](const auto& a, const auto& b) { return a.frame < b.frame; }));
  EXPECT_EQ(events[2].frame, 4);
  EXPECT_EQ(events[2].kind, TrackingEventKind::kHandError);
  EXPECT_EQ(events[3].kind, TrackingEventKind::kReinit);
  for (auto kind : {TrackingEventKind::kHandError, TrackingEventKind::kHandUnseen, TrackingEventKind::kReinit,
                    TrackingEventKind::kJump, TrackingEventKind::kTrackBorn, TrackingEventKind::kTrackDeleted,
                    TrackingEventKind::kHandHidden, TrackingEventKind::kHandBehind})
    EXPECT_FALSE(trackingEventKindName(kind).empty());
  TrackingEventOptions bad;
  bad.jump_mm = -1;
  EXPECT_THROW(bad.check(), Error);
}

// With the hand's trace (hand_trace.csv): steps whose mean shift converged more than 60 mm
// from the palm, 3 or more in a row, are one event at the first of them.
TEST(TrackingEventsTest, ARunOfStepsWithThePalmBehindItsMeanShiftIsOneEvent) {
  Fixture f;
  EXPECT_TRUE(trackingEvents(f.results, f.gt).empty());  // no trace, no such event
  for (int frame = 1; frame < 10; ++frame) {
    HandTraceRecord t;
    t.frame = frame;
    t.track_id = 1;
    t.step.palm = Eigen::Vector3d(0, 0, 1000);
    t.step.shift_found = true;
    t.step.shift = t.step.palm + Eigen::Vector3d(0, frame >= 3 && frame <= 6 ? -70.0 - frame : 0.0, 0);
    t.step.flow = Eigen::Vector3d(0, frame == 4 ? -12.0 : -2.0, 0);
    f.results.hand_trace.push_back(t);
  }
  // Frame 8 alone, 100 mm off: one step is no run; frame 9's shift far off but not found.
  f.results.hand_trace[7].step.shift = f.results.hand_trace[7].step.palm + Eigen::Vector3d(100, 0, 0);
  f.results.hand_trace[8].step.shift_found = false;
  f.results.hand_trace[8].step.shift = f.results.hand_trace[8].step.palm + Eigen::Vector3d(300, 0, 0);
  const auto events = ofKind(trackingEvents(f.results, f.gt), TrackingEventKind::kHandBehind);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].frame, 3);
  EXPECT_EQ(events[0].text, "palm behind its mean shift for 4 steps (up to 76 mm; the flow's step at most 12 mm)");
  TrackingEventOptions longer;
  longer.behind_frames = 5;
  EXPECT_TRUE(ofKind(trackingEvents(f.results, f.gt, longer), TrackingEventKind::kHandBehind).empty());
  longer.behind_frames = 0;
  EXPECT_THROW(longer.check(), Error);
}

TEST(TrackingEventsTest, ARunOfFramesWithTheTrueHandHiddenIsOneEventWithItsError) {
  Fixture f;
  for (int k = 2; k <= 5; ++k) f.results.hand[k].wrist.x() += 10.0 * k;  // 20, 30, 40, 50 mm off
  std::map<int, bool> hidden;
  for (int k = 0; k < 10; ++k) hidden[k] = (k >= 2 && k <= 5) || k == 8;  // 8: a single frame
  const auto events = handHiddenEvents(hidden, f.results, f.gt);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].frame, 2);
  EXPECT_EQ(events[0].kind, TrackingEventKind::kHandHidden);
  EXPECT_EQ(events[0].text, "hand hidden in cam0, 4 frames, 35 mm off");
  EXPECT_EQ(handHiddenEvents(hidden, f.results, f.gt, 1).size(), 2u);
  EXPECT_TRUE(handHiddenEvents({}, f.results, f.gt).empty());
  // Merged with the others, by frame.
  f.results.hand[3].reinit = true;
  const auto merged = mergedEvents(trackingEvents(f.results, f.gt), events);
  ASSERT_EQ(merged.size(), 2u);
  EXPECT_EQ(merged[0].kind, TrackingEventKind::kHandHidden);
  EXPECT_EQ(merged[1].frame, 3);
  EXPECT_EQ(merged[1].kind, TrackingEventKind::kReinit);
}

}  // namespace
}  // namespace triact
