#include "core/recognition/recogniser.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>

#include "core/recognition/segments.h"
#include "core/recognition/training.h"
#include "core/util/error.h"
#include "tests/recognition/scripted_task.h"
#include "tests/support/temp_dir.h"

namespace triact {
namespace {

// Runs the recogniser over a scripted sequence in which the hand is track 7 and another
// track (id 3) moves about elsewhere; returns the frames.
std::vector<RecognitionFrame> recognise(const RecognitionModel& model, const TrainingSequence& s) {
  Recogniser r(model, model.task, s.up, RecognitionOptions{});
  std::vector<RecognitionFrame> out;
  for (size_t i = 0; i < s.frames.size(); ++i) {
    const double t = s.times_s[i];
    const Eigen::Vector3d other(800 + 100 * std::sin(t), -300, 3200);
    out.push_back(r.step(s.frames[i], t, {{3, other}, {7, s.points[i]}}));
  }
  return out;
}

TEST(Recogniser, FollowsTheCycleAndEntersSafetyModeOnAnInterruption) {
  const RecognitionModel model = trainModel({test::scriptedSequence(4, 1, 1)}, TrainingOptions{});
  const TrainingSequence s = test::scriptedSequence(3, 1, 42);
  const auto frames = recognise(model, s);
  // Frame-wise agreement with the script, once the first window is full.
  int agree = 0, counted = 0, relevant = 0;
  for (const auto& f : frames) {
    if (f.frame < 2 * model.window) continue;
    ++counted;
    agree += f.action == labelAt(s.labels, f.frame);
    relevant += f.track_id == 7 || labelAt(s.labels, f.frame) == "unknown";
  }
  EXPECT_GT(double(agree) / counted, 0.8);
  EXPECT_GT(double(relevant) / counted, 0.9);
  // The segments follow the cycle: wipe, transfer, fasten, unknown, ..., as labelled.
  const auto segments = segmentsFromFrames(frames, 4);
  std::vector<std::string> got, want;
  for (const auto& seg : segments) got.push_back(seg.action);
  for (const auto& seg : s.labels) want.push_back(seg.action);
  // Until the first window is full the recogniser is in safety mode, but that start-up is no
  // segment: the first one is the labelled first action.
  ASSERT_TRUE(frames.front().safety);
  EXPECT_EQ(got, want);
  // The interruption: safety mode within 0.5 s (7 frames) of its start, and regular again after.
  const Segment& interruption = s.labels[7];  // after wipe, transfer, fasten, transfer, wipe, transfer, fasten
  ASSERT_EQ(interruption.action, "unknown");
  int entered = -1;
  for (const auto& f : frames)
    if (f.frame >= interruption.begin_frame && f.safety) {
      entered = f.frame;
      break;
    }
  ASSERT_GE(entered, 0);
  EXPECT_LE(entered - interruption.begin_frame, 7);
  EXPECT_FALSE(frames[interruption.end_frame + 30].safety);
}

// Frames 0.. with the given actions; "-" is a frame without a relevant track.
std::vector<RecognitionFrame> framesOf(const std::vector<std::string>& actions) {
  std::vector<RecognitionFrame> out;
  for (size_t i = 0; i < actions.size(); ++i) {
    RecognitionFrame f;
    f.frame = static_cast<int>(i);
    f.safety = actions[i] == "unknown" || actions[i] == "-";
    f.action = actions[i] == "-" ? "unknown" : actions[i];
    f.track_id = actions[i] == "-" ? -1 : 3;
    out.push_back(f);
  }
  return out;
}

std::vector<std::string> repeat(const std::string& action, int n) { return std::vector<std::string>(n, action); }

TEST(Segments, TheStartUpIsNoSegmentAndAShortFirstRunJoinsTheNext) {
  // Start-up (4 frames without a track), 2 frames of safety while the evidence builds up,
  // then transfer; later a 2-frame flicker inside screw, and a track lost mid-sequence.
  std::vector<std::string> a = repeat("-", 4);
  for (const auto& part : {repeat("unknown", 2), repeat("transfer", 6), repeat("screw", 5), repeat("plug", 2),
                           repeat("screw", 5), repeat("-", 6), repeat("transfer", 6)})
    a.insert(a.end(), part.begin(), part.end());
  const auto segments = segmentsFromFrames(framesOf(a), 4);
  ASSERT_EQ(segments.size(), 4u);
  EXPECT_EQ(segments[0].action, "transfer");
  EXPECT_EQ(segments[0].begin_frame, 4);  // the start-up's 4 frames are left out
  EXPECT_EQ(segments[0].end_frame, 11);
  EXPECT_EQ(segments[1].action, "screw");
  EXPECT_EQ(segments[1].end_frame, 23);   // the plug flicker joined it
  EXPECT_EQ(segments[2].action, "unknown");  // no track mid-sequence: safety, a segment of unknown
  EXPECT_EQ(segments[2].begin_frame, 24);
  EXPECT_EQ(segments[3].action, "transfer");
  // With a lag the first segment moves back too, but not before the sequence's first frame.
  const auto lagged = segmentsFromFrames(framesOf(a), 4, 6);
  ASSERT_EQ(lagged.size(), 4u);
  EXPECT_EQ(lagged[0].begin_frame, 0);
  EXPECT_EQ(lagged[1].begin_frame, 12 - 6);
  // Without a start-up the first segment begins at the first frame, as before.
  const auto plain = segmentsFromFrames(framesOf(repeat("clean", 10)), 4, 3);
  ASSERT_EQ(plain.size(), 1u);
  EXPECT_EQ(plain[0].begin_frame, 0);
  EXPECT_EQ(plain[0].end_frame, 9);
}

// A transfer leads to the next action of the task's cycle: one between two runs of the same
// action was that action's motion read as a transfer, unless the cycle follows the action by
// itself. Without the cycle nothing is known of that.
TEST(Segments, ATransferBackToTheActionItLeftIsPartOfThatActionUnlessTheCycleRepeatsIt) {
  std::vector<std::string> a;
  for (const auto& part :
       {repeat("screw", 10), repeat("transfer", 7), repeat("screw", 10), repeat("transfer", 8), repeat("plug", 10)})
    a.insert(a.end(), part.begin(), part.end());
  const auto merged = segmentsFromFrames(framesOf(a), 4, 0, 0, SegmentTask{{"screw", "plug"}, {}});
  ASSERT_EQ(merged.size(), 3u);
  EXPECT_EQ(merged[0].action, "screw");
  EXPECT_EQ(merged[0].begin_frame, 0);
  EXPECT_EQ(merged[0].end_frame, 26);
  EXPECT_EQ(merged[1].action, "transfer");  // to the next action: a transfer
  EXPECT_EQ(merged[1].begin_frame, 27);
  EXPECT_EQ(merged[2].action, "plug");
  for (const std::vector<std::string>& cycle :
       {std::vector<std::string>{}, {"screw", "screw", "plug"}, {"plug", "clean"}}) {
    const auto kept = segmentsFromFrames(framesOf(a), 4, 0, 0, SegmentTask{cycle, {}});
    ASSERT_EQ(kept.size(), 5u) << cycle.size();
    EXPECT_EQ(kept[1].action, "transfer");
    EXPECT_EQ(kept[1].begin_frame, 10);
  }
}

// The way back from an interruption is the transfer to the action it arrives at, and lasts at
// least that transfer's trained duration (here 10 frames to plug, 12 to screw): a way back
// recognised for its last 4 frames begins 6 frames earlier, and one not recognised at all is
// put before the action, out of the unknown segment's end; an unknown segment keeps min_frames.
TEST(Segments, TheWayBackFromAnInterruptionLastsAtLeastItsTransfersTrainedDuration) {
  std::vector<std::string> a;
  for (const auto& part : {repeat("screw", 10), repeat("unknown", 30), repeat("transfer", 4), repeat("plug", 20),
                           repeat("transfer", 8), repeat("screw", 10), repeat("unknown", 30), repeat("screw", 10),
                           repeat("transfer", 8), repeat("plug", 10), repeat("unknown", 6), repeat("screw", 10)})
    a.insert(a.end(), part.begin(), part.end());
  const SegmentTask task{{"screw", "plug"}, {{"plug", 10}, {"screw", 12}}};
  const auto s = segmentsFromFrames(framesOf(a), 4, 0, 0, task);
  const std::vector<Segment> expected = {
      {0, 9, "screw"},    {10, 33, "unknown"},   {34, 43, "transfer"},   {44, 63, "plug"},    {64, 71, "transfer"},
      {72, 81, "screw"},  {82, 99, "unknown"},   {100, 111, "transfer"}, {112, 121, "screw"}, {122, 129, "transfer"},
      {130, 139, "plug"}, {140, 143, "unknown"}, {144, 145, "transfer"}, {146, 155, "screw"}};
  ASSERT_EQ(s.size(), expected.size());
  for (size_t k = 0; k < s.size(); ++k) {
    EXPECT_EQ(s[k].action, expected[k].action) << k;
    EXPECT_EQ(s[k].begin_frame, expected[k].begin_frame) << k;
    EXPECT_EQ(s[k].end_frame, expected[k].end_frame) << k;
  }
  // Without the transfers' durations the segments are the frames' own.
  const auto plain = segmentsFromFrames(framesOf(a), 4, 0, 0, SegmentTask{task.cycle, {}});
  ASSERT_EQ(plain.size(), 12u);
  EXPECT_EQ(plain[1].end_frame, 39);
  EXPECT_EQ(plain[2].begin_frame, 40);
}

// The model's way-back durations: each transfer state's trained duration, in frames of the
// sequence's frame interval, under the action it leads to.
TEST(Segments, TheTaskOfAModelHasItsCycleAndTheDurationOfTheTransferToEachAction) {
  RecognitionModel m;
  m.task = Task::defaultTask();
  m.states = taskStates(m.task);
  for (auto& st : m.states) st.duration_s = st.name == transferStateName("clean", "plug") ? 1.0 : 3.0;
  const SegmentTask t = segmentTask(m, 1000.0 / 14.0);
  EXPECT_EQ(t.cycle, m.task.cycle);
  ASSERT_EQ(t.arrival_frames.size(), m.task.cycle.size());
  EXPECT_EQ(t.arrival_frames.at("plug"), 14);
  EXPECT_EQ(t.arrival_frames.at(m.task.cycle.front()), 42);
}

TEST(Segments, TheFirstDecisionAfterTheStartUpCoversTheWindowItWasMadeOn) {
  // Start-up: 4 frames without a full window, 2 of safety while the evidence builds up; then a
  // transfer for 3 frames, and screw. The window of the first decision (frame 6) began at frame 0.
  std::vector<std::string> a = repeat("-", 4);
  for (const auto& part : {repeat("unknown", 2), repeat("transfer", 3), repeat("screw", 20)})
    a.insert(a.end(), part.begin(), part.end());
  const auto segments = segmentsFromFrames(framesOf(a), 4, 4, 8);
  ASSERT_EQ(segments.size(), 2u);
  EXPECT_EQ(segments[0].action, "transfer");
  EXPECT_EQ(segments[0].begin_frame, 0);
  EXPECT_EQ(segments[0].end_frame, 8 - 4);  // moved back by the lag
  EXPECT_EQ(segments[1].action, "screw");
  EXPECT_EQ(segments[1].begin_frame, 9 - 4);
  EXPECT_EQ(segments[1].end_frame, 28);
  // Without the window, the start-up's safety is an unknown segment and the short transfer joins it.
  const auto old = segmentsFromFrames(framesOf(a), 4, 4);
  ASSERT_EQ(old.size(), 2u);
  EXPECT_EQ(old[0].action, "unknown");
  EXPECT_EQ(old[1].action, "screw");
  // Safety after the first regular frame is no start-up: an interruption stays a segment.
  std::vector<std::string> b = a;
  for (int i = 14; i < 20; ++i) b[i] = "unknown";
  const auto interrupted = segmentsFromFrames(framesOf(b), 4, 4, 8);
  ASSERT_EQ(interrupted.size(), 4u);
  EXPECT_EQ(interrupted[2].action, "unknown");
  EXPECT_EQ(interrupted[2].begin_frame, 14 - 4);
}

// A transfer not yet confirmed is in safety mode but recognised: it is no start-up.
TEST(Segments, AnUnconfirmedTransferAtTheStartIsASegment) {
  std::vector<std::string> a = repeat("-", 4);
  for (const auto& part : {repeat("unknown", 2), repeat("transfer", 9), repeat("screw", 20)})
    a.insert(a.end(), part.begin(), part.end());
  auto frames = framesOf(a);
  for (int i = 6; i < 9; ++i) frames[i].safety = true;  // the transfer's first 3 steps
  const auto segments = segmentsFromFrames(frames, 4, 4, 8);
  ASSERT_EQ(segments.size(), 2u);
  EXPECT_EQ(segments[0].action, "transfer");
  EXPECT_EQ(segments[0].begin_frame, 0);  // from where the first decision's window began
  EXPECT_EQ(segments[1].action, "screw");
}

// A short run is flicker and joins the run before it, except a transfer from an interruption
// back to a known action: the hand returning to the task, seen for a few frames only.
TEST(Segments, AShortTransferBackFromAnInterruptionIsASegment) {
  auto segmentsOf = [](std::initializer_list<std::vector<std::string>> parts) {
    std::vector<std::string> a;
    for (const auto& part : parts) a.insert(a.end(), part.begin(), part.end());
    return segmentsFromFrames(framesOf(a), 6, 4);
  };
  const auto back = segmentsOf({repeat("screw", 10), repeat("unknown", 10), repeat("transfer", 4), repeat("clean", 10)});
  ASSERT_EQ(back.size(), 4u);
  EXPECT_EQ(back[2].action, "transfer");
  EXPECT_EQ(back[2].begin_frame, 20 - 4);  // moved back by the lag, as every segment
  EXPECT_EQ(back[2].end_frame, 23 - 4);
  EXPECT_EQ(back[3].action, "clean");
  // Flicker stays flicker: inside an action, inside an interruption, into one that is short itself.
  for (const auto& flicker : {segmentsOf({repeat("screw", 10), repeat("transfer", 4), repeat("screw", 10)}),
                              segmentsOf({repeat("unknown", 10), repeat("transfer", 4), repeat("unknown", 10)}),
                              segmentsOf({repeat("unknown", 10), repeat("transfer", 4), repeat("clean", 3),
                                          repeat("unknown", 10)})})
    EXPECT_EQ(flicker.size(), 1u);
  const auto plug = segmentsOf({repeat("unknown", 10), repeat("plug", 4), repeat("clean", 10)});
  ASSERT_EQ(plug.size(), 2u);  // only a transfer is the way back
  EXPECT_EQ(plug[0].action, "unknown");
}

// A transfer never confirmed (in safety mode) that leads into an unknown segment was the way
// out into the interruption: the unknown segment begins where it began. A confirmed transfer,
// or one followed by unknown flicker only, stays a transfer. The way back from the
// interruption is a transfer, its arrival too: unknown for at most a window before the action.
TEST(Segments, AnUnconfirmedTransferIntoAnInterruptionBelongsToIt) {
  // The segments of the runs `parts`, the frames [from, to) of each of `unconfirmed` in
  // safety mode, as "action begin-end" joined by ", ".
  auto segmentsOf = [](std::initializer_list<std::vector<std::string>> parts,
                       std::vector<std::pair<int, int>> unconfirmed, int window = 0) {
    std::vector<std::string> a;
    for (const auto& part : parts) a.insert(a.end(), part.begin(), part.end());
    auto frames = framesOf(a);
    for (const auto& [from, to] : unconfirmed)
      for (int i = from; i < to; ++i) frames[i].safety = true;
    std::string out;
    for (const auto& seg : segmentsFromFrames(frames, 6, 0, window))
      out += (out.empty() ? "" : ", ") + seg.action + " " + std::to_string(seg.begin_frame) + "-" +
             std::to_string(seg.end_frame);
    return out;
  };
  // The unknown segment begins where the way out began (frame 10), not at 13.
  EXPECT_EQ(
      segmentsOf({repeat("screw", 10), repeat("transfer", 3), repeat("unknown", 10), repeat("clean", 10)}, {{10, 13}}),
      "screw 0-9, unknown 10-22, clean 23-32");
  // ... also when the way out is broken by unknown flicker.
  EXPECT_EQ(segmentsOf({repeat("screw", 10), repeat("transfer", 3), repeat("unknown", 2), repeat("transfer", 2),
                        repeat("unknown", 10), repeat("clean", 10)},
                       {{10, 13}, {15, 17}}),
            "screw 0-9, unknown 10-26, clean 27-36");
  // Confirmed after its first 3 steps: a transfer, then the interruption.
  EXPECT_EQ(
      segmentsOf({repeat("screw", 10), repeat("transfer", 8), repeat("unknown", 10), repeat("clean", 10)}, {{10, 13}}),
      "screw 0-9, transfer 10-17, unknown 18-27, clean 28-37");
  // Followed by 2 frames of unknown only (flicker), the 3 unconfirmed frames are not taken for
  // unknown: they and the flicker join the screw, as before.
  EXPECT_EQ(
      segmentsOf({repeat("screw", 10), repeat("transfer", 3), repeat("unknown", 2), repeat("screw", 10)}, {{10, 13}}),
      "screw 0-24");
  // The way back, never confirmed, then 6 frames of unknown as it arrives (a window: 8): a
  // transfer up to the clean. 9 frames of unknown are more than a window: another
  // interruption, which the way between the two belongs to.
  EXPECT_EQ(segmentsOf({repeat("screw", 10), repeat("unknown", 10), repeat("transfer", 7), repeat("unknown", 6),
                        repeat("clean", 10)},
                       {{20, 27}}, 8),
            "screw 0-9, unknown 10-19, transfer 20-32, clean 33-42");
  EXPECT_EQ(segmentsOf({repeat("screw", 10), repeat("unknown", 10), repeat("transfer", 7), repeat("unknown", 9),
                        repeat("clean", 10)},
                       {{20, 27}}, 8),
            "screw 0-9, unknown 10-35, clean 36-45");
  // Without a window the arrival is not told from an interruption either.
  EXPECT_EQ(segmentsOf({repeat("screw", 10), repeat("unknown", 10), repeat("transfer", 7), repeat("unknown", 6),
                        repeat("clean", 10)},
                       {{20, 27}}),
            "screw 0-9, unknown 10-32, clean 33-42");
}

// An interruption shorter than SegmentTask::min_unknown_frames is no segment: its unknown run
// joins the segment before it (a hand slipping off for a few frames of a transfer), however
// long min_frames is; one that lasts that long is an unknown segment. segmentTask gives it from
// the interruption's shortest duration in seconds.
TEST(Segments, AnInterruptionShorterThanTheShortestOneReportedJoinsTheSegmentBefore) {
  auto actions = [](int unknown) {
    auto a = repeat("clean", 20);
    for (const auto& s : repeat("unknown", unknown)) a.push_back(s);
    for (const auto& s : repeat("transfer", 10)) a.push_back(s);
    for (const auto& s : repeat("plug", 20)) a.push_back(s);
    return a;
  };
  auto names = [](const std::vector<Segment>& segments) {
    std::vector<std::string> out;
    for (const auto& s : segments) out.push_back(s.action);
    return out;
  };
  SegmentTask task;
  task.min_unknown_frames = 14;
  using Names = std::vector<std::string>;
  // Without the minimum, 6 frames of unknown (min_frames) are an interruption.
  EXPECT_EQ(names(segmentsFromFrames(framesOf(actions(6)), 6)), (Names{"clean", "unknown", "transfer", "plug"}));
  const auto joined = segmentsFromFrames(framesOf(actions(13)), 6, 0, 0, task);
  EXPECT_EQ(names(joined), (Names{"clean", "transfer", "plug"}));
  ASSERT_EQ(joined.size(), 3u);
  EXPECT_EQ(joined[0].end_frame, 20 + 13 - 1);  // the clean goes on over the unknown frames
  EXPECT_EQ(names(segmentsFromFrames(framesOf(actions(14)), 6, 0, 0, task)),
            (Names{"clean", "unknown", "transfer", "plug"}));
  // The transfers and actions keep min_frames: a 6-frame transfer is still a segment.
  auto transfer6 = repeat("clean", 20);
  for (const auto& s : repeat("transfer", 6)) transfer6.push_back(s);
  for (const auto& s : repeat("plug", 20)) transfer6.push_back(s);
  EXPECT_EQ(names(segmentsFromFrames(framesOf(transfer6), 6, 0, 0, task)), (Names{"clean", "transfer", "plug"}));
  // 1 s at 14 frames per second is 14 frames; 0 s is off.
  RecognitionModel m;
  m.task = Task::defaultTask();
  m.states = taskStates(m.task);
  EXPECT_EQ(segmentTask(m, 1000.0 / 14.0, 1.0).min_unknown_frames, 14);
  EXPECT_EQ(segmentTask(m, 1000.0 / 14.0, 0.0).min_unknown_frames, 0);
  EXPECT_EQ(segmentTask(m, 1000.0 / 14.0).min_unknown_frames, 0);
}

// The run a recording ends in is the recogniser's present, not flicker: no action follows
// it to show that it was one. It is a segment however short, a single last frame too.
TEST(Segments, TheRunTheRecordingEndsInIsASegmentHoweverShort) {
  const auto ends = segmentsFromFrames(framesOf([] {
                                         auto a = repeat("screw", 10);
                                         for (const auto& s : repeat("clean", 3)) a.push_back(s);
                                         return a;
                                       }()),
                                       6, 4);
  ASSERT_EQ(ends.size(), 2u);
  EXPECT_EQ(ends[0].action, "screw");
  EXPECT_EQ(ends[0].end_frame, 9 - 4);
  EXPECT_EQ(ends[1].action, "clean");
  EXPECT_EQ(ends[1].begin_frame, 10 - 4);  // moved back by the lag
  EXPECT_EQ(ends[1].end_frame, 12);        // and ending at the last frame
  auto blip = repeat("screw", 10);
  blip.push_back("clean");
  const auto one = segmentsFromFrames(framesOf(blip), 6, 4);
  ASSERT_EQ(one.size(), 2u);
  EXPECT_EQ(one[0].action, "screw");
  EXPECT_EQ(one[0].end_frame, 9 - 4);
  EXPECT_EQ(one[1].action, "clean");
  EXPECT_EQ(one[1].begin_frame, 10 - 4);
  EXPECT_EQ(one[1].end_frame, 10);
  // The same 3 frames before the end are flicker when the action before them goes on.
  auto inside = repeat("screw", 10);
  for (const auto& s : {"clean", "clean", "clean", "screw", "screw"}) inside.push_back(s);
  EXPECT_EQ(segmentsFromFrames(framesOf(inside), 6, 4).size(), 1u);
}

// A transfer just begun cannot be told from an interruption's way out: its first
// confirm_transfer_steps steps (-1: all) are in safety mode, with the transfer still recognised.
// The recognised actions are the same as without.
TEST(Recogniser, ATransferBegunIsInSafetyModeUntilConfirmed) {
  const RecognitionModel model = trainModel({test::scriptedSequence(4, 1, 1)}, TrainingOptions{});
  // Without an interruption, and with one: the transfer back from it, after safety mode, is
  // confirmed anew.
  for (const int interrupt_after : {-1, 1}) {
    const TrainingSequence s = test::scriptedSequence(3, interrupt_after, 42);
    auto run = [&](int confirm) {
      RecognitionOptions o;
      o.confirm_transfer_steps = confirm;
      o.min_class_share = 0.0;  // safety while it cannot decide is another test's
      Recogniser r(model, model.task, s.up, o);
      std::vector<RecognitionFrame> out;
      for (size_t i = 0; i < s.frames.size(); ++i) out.push_back(r.step(s.frames[i], s.times_s[i], {{7, s.points[i]}}));
      return out;
    };
    const auto plain = run(0), confirmed = run(3), whole = run(-1);
    ASSERT_EQ(plain.size(), confirmed.size());
    ASSERT_EQ(plain.size(), whole.size());
    // -1: every step of every transfer.
    for (size_t i = 0; i < plain.size(); ++i) {
      EXPECT_EQ(plain[i].action, whole[i].action) << "frame " << i;
      if (plain[i].action == "transfer") {
        EXPECT_TRUE(whole[i].safety) << "frame " << i;
      } else {
        EXPECT_EQ(plain[i].safety, whole[i].safety) << "frame " << i;
      }
    }
    int transfers = 0;
    for (size_t i = 1; i < plain.size(); ++i) {
      EXPECT_EQ(plain[i].action, confirmed[i].action) << "frame " << i;
      if (plain[i].action != "transfer" || plain[i - 1].action == "transfer" || plain[i].safety) continue;
      // A transfer begins in regular mode without confirmation: with it, 3 steps of safety.
      ++transfers;
      for (size_t k = i; k < i + 3 && k < plain.size() && plain[k].action == "transfer"; ++k)
        EXPECT_TRUE(confirmed[k].safety) << "frame " << k << ", interruption after " << interrupt_after;
      size_t k = i;
      while (k < plain.size() && plain[k].action == "transfer") ++k;
      if (k - i > 4 && !plain[i + 3].safety) {
        EXPECT_FALSE(confirmed[i + 3].safety) << "frame " << i + 3;
      }
    }
    EXPECT_GE(transfers, 3);
  }
}

// After safety mode, another track than the working hand's needs regular_after_other_track
// steps of evidence to take the mode back to regular while the working hand's track is still
// seen, regular_after_lost_track when it is gone; the working hand's own track, regular_after.
TEST(Recogniser, AnotherTrackLeavesSafetyModeOnlyOnLongerEvidence) {
  const RecognitionModel model = trainModel({test::scriptedSequence(4, 1, 1)}, TrainingOptions{});
  const TrainingSequence s = test::scriptedSequence(3, -1, 42);
  // Until frame 40 the hand is track 7; from 44 on it is track `after`. Frames [40, 44) have no
  // track, unless track 7 stays: then it moves about elsewhere from frame 40 on.
  constexpr size_t kGapBegin = 40, kGapEnd = 44;
  // With `hand_given`, stage 2's hand track is given to each step: 7, then `after` from frame 44.
  auto run = [&](int other_track_steps, int lost_track_steps, int after, bool stays, bool hand_given = false) {
    RecognitionOptions o;
    o.regular_after_other_track = other_track_steps;
    o.regular_after_lost_track = lost_track_steps;
    o.confirm_transfer_steps = 0;  // the transfers' own safety mode is another test's
    o.min_class_share = 0.0;       // and safety while it cannot decide
    Recogniser r(model, model.task, s.up, o);
    std::vector<RecognitionFrame> out;
    for (size_t i = 0; i < s.frames.size(); ++i) {
      std::vector<TrackPosition> tracks;
      if (i < kGapBegin || i >= kGapEnd) tracks.push_back({i < kGapBegin ? 7 : after, s.points[i]});
      if (stays && i >= kGapBegin)
        tracks.push_back({7, Eigen::Vector3d(800 + 100 * std::sin(s.times_s[i]), -300, 3200)});
      const int hand = !hand_given ? -1 : i < kGapEnd ? 7 : after;
      out.push_back(r.step(s.frames[i], s.times_s[i], tracks, hand));
    }
    return out;
  };
  auto firstRegularAfterGap = [&](const std::vector<RecognitionFrame>& frames) {
    for (size_t i = kGapEnd; i < frames.size(); ++i)
      if (!frames[i].safety) return static_cast<int>(i);
    return -1;
  };
  auto sameModes = [](const std::vector<RecognitionFrame>& a, const std::vector<RecognitionFrame>& b) {
    for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].safety, b[i].safety) << "frame " << i;
  };
  // Another track takes over: 4 more steps of evidence before regular with 6 steps than with
  // 2, and never regular where the shorter rule is in safety mode.
  auto expectLater = [&](const std::vector<RecognitionFrame>& shorter, const std::vector<RecognitionFrame>& longer) {
    const int first_short = firstRegularAfterGap(shorter), first_long = firstRegularAfterGap(longer);
    ASSERT_GE(first_short, 0);
    ASSERT_GE(first_long, 0);
    EXPECT_EQ(longer[first_long].track_id, 9);
    EXPECT_GE(first_long, first_short + 4);
    for (size_t i = 0; i < shorter.size(); ++i) EXPECT_TRUE(longer[i].safety || !shorter[i].safety) << "frame " << i;
  };
  // The working hand's own track comes back: the options change nothing.
  const auto same2 = run(2, 2, 7, false);
  ASSERT_FALSE(same2[kGapBegin - 1].safety);  // regular before the gap, on track 7
  sameModes(same2, run(6, 6, 7, false));
  // Track 7 gone: regular_after_lost_track counts, regular_after_other_track does not.
  const auto lost6 = run(2, 6, 9, false);
  expectLater(run(2, 2, 9, false), lost6);
  sameModes(lost6, run(6, 6, 9, false));
  // Track 7 still seen, elsewhere: the other way round.
  const auto seen6 = run(6, 2, 9, true);
  expectLater(run(2, 2, 9, true), seen6);
  sameModes(seen6, run(6, 6, 9, true));
  // Stage 2 handing the hand over to track 9: that is the working hand's track then, and
  // regular_after counts, not regular_after_other_track (new particles favour it too, so the
  // frames are not those of the 2-step rule exactly).
  const auto handed = run(6, 6, 9, true, true);
  const int first_handed = firstRegularAfterGap(handed);
  ASSERT_GE(first_handed, 0);
  EXPECT_EQ(handed[first_handed].track_id, 9);
  EXPECT_LE(first_handed, firstRegularAfterGap(seen6) - 4);
}

// Stage 2 hands the hand over to a track born a step before (it found the hand again there):
// with handover_frames, once that track has that many frames its window is read (its first
// position before them), and regular mode comes sooner than after a full window of its own;
// without a hand-over (no hand given) the option changes nothing.
TEST(Recogniser, AHandHandedOverToAYoungTrackIsReadBeforeItHasAFullWindow) {
  const RecognitionModel model = trainModel({test::scriptedSequence(4, 1, 1)}, TrainingOptions{});
  const TrainingSequence s = test::scriptedSequence(3, -1, 42);
  constexpr int kBorn = 44;  // track 9, on the hand from here; track 7 elsewhere from 40
  const int w = model.window;
  auto run = [&](int handover_frames, bool hand_given) {
    RecognitionOptions o;
    o.handover_frames = handover_frames;
    o.confirm_transfer_steps = 0;
    o.min_class_share = 0.0;
    Recogniser r(model, model.task, s.up, o);
    std::vector<RecognitionFrame> out;
    for (size_t i = 0; i < s.frames.size(); ++i) {
      const int f = static_cast<int>(i);
      std::vector<TrackPosition> tracks;
      if (f < 40)
        tracks.push_back({7, s.points[i]});
      else
        tracks.push_back({7, Eigen::Vector3d(800 + 100 * std::sin(s.times_s[i]), -300, 3200)});
      if (f >= kBorn) tracks.push_back({9, s.points[i]});
      out.push_back(r.step(s.frames[i], s.times_s[i], tracks, !hand_given ? -1 : f < kBorn ? 7 : 9));
    }
    return out;
  };
  auto first = [&](const std::vector<RecognitionFrame>& frames,
                   const std::function<bool(const RecognitionFrame&)>& is) {
    for (size_t i = kBorn; i < frames.size(); ++i)
      if (is(frames[i])) return static_cast<int>(i);
    return -1;
  };
  auto on9 = [](const RecognitionFrame& f) { return f.track_id == 9; };
  auto regular9 = [](const RecognitionFrame& f) { return f.track_id == 9 && !f.safety; };
  const auto off = run(0, true), four = run(4, true);
  EXPECT_EQ(first(off, on9), kBorn + w - 1);  // a full window of its own
  EXPECT_EQ(first(four, on9), kBorn + 3);     // its 4th frame
  ASSERT_GE(first(off, regular9), 0);
  ASSERT_GE(first(four, regular9), 0);
  EXPECT_LE(first(four, regular9), first(off, regular9) - 2);
  const auto plain_off = run(0, false), plain_four = run(4, false);
  for (size_t i = 0; i < plain_off.size(); ++i) {
    EXPECT_EQ(plain_off[i].safety, plain_four[i].safety) << "frame " << i;
    EXPECT_EQ(plain_off[i].track_id, plain_four[i].track_id) << "frame " << i;
  }
  RecognitionOptions bad;
  bad.handover_frames = -1;
  EXPECT_THROW(bad.check(), Error);
}

// While stage 2's hand (the hand track given to step) reads as unknown, a track far from it is
// no evidence for a known action: the hand away at the toolbox, a piece of the body near an
// action's location read as that action.
TEST(Recogniser, WhileTheHandReadsUnknownAFarTrackIsNoEvidence) {
  const RecognitionModel model = trainModel({test::scriptedSequence(4, 1, 1)}, TrainingOptions{});
  const TrainingSequence s = test::scriptedSequence(3, 1, 42);
  const Segment& fasten = s.labels[2];
  const Segment& interruption = s.labels[7];
  ASSERT_EQ(fasten.action, "fasten");
  ASSERT_EQ(interruption.action, "unknown");
  // Over the interruption, track 9 does the first fasten again at its location, 600 mm and
  // more from the hand (track 7) far above.
  auto run = [&](double distance_mm, bool hand_given) {
    RecognitionOptions o;
    o.unknown_hand_mm = distance_mm;
    Recogniser r(model, model.task, s.up, o);
    std::vector<RecognitionFrame> out;
    for (size_t i = 0; i < s.frames.size(); ++i) {
      const int f = s.frames[i];
      std::vector<TrackPosition> tracks{{7, s.points[i]}};
      if (f >= interruption.begin_frame && f <= interruption.end_frame)
        tracks.push_back({9, s.points[static_cast<size_t>(fasten.begin_frame + f - interruption.begin_frame)]});
      out.push_back(r.step(f, s.times_s[i], tracks, hand_given ? 7 : -1));
    }
    return out;
  };
  auto regularOn9 = [](const std::vector<RecognitionFrame>& frames) {
    int n = 0;
    for (const auto& f : frames) n += !f.safety && f.track_id == 9;
    return n;
  };
  // Without the rule (off, no hand given, or track 9 nearer than the distance), track 9's
  // fasten takes the mode back to regular during the interruption.
  EXPECT_GT(regularOn9(run(0.0, true)), 0);
  EXPECT_GT(regularOn9(run(250.0, false)), 0);
  EXPECT_GT(regularOn9(run(1000.0, true)), 0);
  const auto with = run(250.0, true);
  EXPECT_EQ(regularOn9(with), 0);
  // The hand coming back is regular again.
  const RecognitionFrame& back = with[static_cast<size_t>(interruption.end_frame + 30)];
  EXPECT_FALSE(back.safety);
  EXPECT_EQ(back.track_id, 7);
  RecognitionOptions bad;
  bad.unknown_hand_mm = -1.0;
  EXPECT_THROW(bad.check(), triact::Error);
}

// While the recognised class has less than min_class_share of the class likelihoods the system
// cannot decide: safety mode, the recognised actions and tracks as without. Regular mode comes
// back only after regular_after (2) steps in a row that have the share: the step after an
// undecided one is still in safety mode.
TEST(Recogniser, IsInSafetyModeWhileItCannotDecide) {
  const RecognitionModel model = trainModel({test::scriptedSequence(4, 1, 1)}, TrainingOptions{});
  const TrainingSequence s = test::scriptedSequence(3, 1, 42);
  const auto classes = model.classNames();
  auto run = [&](double share) {
    RecognitionOptions o;
    o.min_class_share = share;
    o.confirm_transfer_steps = 0;  // the transfers' own safety mode is another test's
    Recogniser r(model, model.task, s.up, o);
    std::vector<RecognitionFrame> out;
    for (size_t i = 0; i < s.frames.size(); ++i) out.push_back(r.step(s.frames[i], s.times_s[i], {{7, s.points[i]}}));
    return out;
  };
  const auto off = run(0.0), on = run(0.9);
  auto share = [&](size_t i) {
    const auto k = std::find(classes.begin(), classes.end(), on[i].action) - classes.begin();
    return on[i].likelihood[k];
  };
  int undecided = 0, after_undecided = 0;
  for (size_t i = 0; i < off.size(); ++i) {
    EXPECT_EQ(on[i].action, off[i].action) << "frame " << i;
    EXPECT_EQ(on[i].track_id, off[i].track_id) << "frame " << i;
    if (on[i].safety == off[i].safety) continue;
    EXPECT_TRUE(on[i].safety) << "frame " << i;
    if (share(i) < 0.9) {
      ++undecided;
    } else {
      // The step after an undecided one, in safety mode although it has the share.
      ASSERT_GT(i, 0u);
      EXPECT_LT(share(i - 1), 0.9) << "frame " << i;
      EXPECT_TRUE(on[i - 1].safety) << "frame " << i;
      ++after_undecided;
    }
  }
  EXPECT_GT(undecided, 0);
  EXPECT_GT(after_undecided, 0);
  // Where the recognised class has the share in this step and the one before, the mode is as
  // without.
  for (size_t i = 1; i < off.size(); ++i)
    if (share(i) >= 0.9 && share(i - 1) >= 0.9 && on[i].action == on[i - 1].action) {
      EXPECT_EQ(on[i].safety, off[i].safety) << "frame " << i;
    }
}

// New particles go to the working hand's track (fresh_on_working). What that gains shows on the
// benchmark (see the option); on the script, among many other tracks, the filter changes and
// still follows the script as well, back to regular on the hand's track as soon after the
// interruption (within 3 frames).
TEST(Recogniser, NewParticlesFavourTheWorkingHandsTrack) {
  const RecognitionModel model = trainModel({test::scriptedSequence(4, 1, 1)}, TrainingOptions{});
  const TrainingSequence s = test::scriptedSequence(3, 1, 42);
  const Segment& interruption = s.labels[7];
  ASSERT_EQ(interruption.action, "unknown");
  struct Outcome {
    int back = -1, agree = 0;
    std::vector<double> likelihoods;
  };
  auto run = [&](double on_working) {
    RecognitionOptions o;
    o.fresh_on_working = on_working;
    Recogniser r(model, model.task, s.up, o);
    Outcome out;
    for (size_t i = 0; i < s.frames.size(); ++i) {
      std::vector<TrackPosition> tracks{{7, s.points[i]}};
      for (int k = 0; k < 12; ++k)  // others moving about elsewhere
        tracks.push_back({20 + k, Eigen::Vector3d(700 + 60 * k + 80 * std::sin(s.times_s[i] + k), -300, 3200)});
      const RecognitionFrame f = r.step(s.frames[i], s.times_s[i], tracks);
      if (out.back < 0 && s.frames[i] > interruption.end_frame && !f.safety && f.track_id == 7) out.back = s.frames[i];
      out.agree += s.frames[i] >= 2 * model.window && f.action == labelAt(s.labels, s.frames[i]);
      out.likelihoods.insert(out.likelihoods.end(), f.likelihood.begin(), f.likelihood.end());
    }
    return out;
  };
  const Outcome spread = run(0.0), working = run(1.0);
  EXPECT_NE(spread.likelihoods, working.likelihoods);
  ASSERT_GE(spread.back, 0);
  ASSERT_GE(working.back, 0);
  EXPECT_LE(std::abs(working.back - spread.back), 3);
  EXPECT_GE(working.agree, 0.98 * spread.agree);
  RecognitionOptions bad;
  bad.fresh_on_working = 1.5;
  EXPECT_THROW(bad.check(), triact::Error);
}

TEST(Recogniser, IsInSafetyModeWithoutTracksAndAfterADroppedFrame) {
  const RecognitionModel model = trainModel({test::scriptedSequence(4, 1, 1)}, TrainingOptions{});
  const TrainingSequence s = test::scriptedSequence(1, -1, 5);
  RecognitionOptions decided;
  decided.min_class_share = 0.0;  // safety while it cannot decide is another test's
  Recogniser r(model, model.task, s.up, decided);
  RecognitionFrame f;
  for (int i = 0; i < 30; ++i) f = r.step(s.frames[i], s.times_s[i], {{1, s.points[i]}});
  EXPECT_FALSE(f.safety);
  f = r.step(30, s.times_s[30], {});  // no track
  EXPECT_TRUE(f.safety);
  EXPECT_EQ(f.action, "unknown");
  EXPECT_EQ(f.track_id, -1);
  // A track the tracker no longer observes (a hidden hand's, held where it was) is no evidence:
  // safety once its window holds no observation, even with the classifiers' unknown and the
  // matching's minimum switched off (no other test could send it to safety). The same still
  // position observed (a hand holding still at the plug) stays evidence.
  RecognitionOptions trusting = decided;
  trusting.unknown_threshold = 1.0;
  trusting.min_likelihood = 0.0;
  for (const bool observed : {false, true}) {
    Recogniser r3(model, model.task, s.up, trusting);
    for (int i = 0; i < 30; ++i) f = r3.step(s.frames[i], s.times_s[i], {{1, s.points[i]}});
    ASSERT_FALSE(f.safety);
    for (int i = 30; i < 30 + model.window; ++i) f = r3.step(s.frames[i], s.times_s[i], {{1, s.points[29], observed}});
    EXPECT_EQ(f.safety, !observed) << "observed " << observed;
    if (!observed) {
      EXPECT_EQ(f.action, "unknown");
    }
  }
  Recogniser r2(model, model.task, s.up, decided);
  for (int i = 0; i < 30; ++i) f = r2.step(s.frames[i], s.times_s[i], {{1, s.points[i]}});
  f = r2.step(35, s.times_s[35], {{1, s.points[35]}});  // frames 30-34 dropped
  EXPECT_TRUE(f.safety);
}

TEST(Recogniser, APoorMatchOfTheRecognisedStateIsSafetyEvenWithoutTheUnknownClassifier) {
  // With the classifiers' unknown switched off, the interruption (a wander far above the
  // workpiece) goes to safety because the state recognised matches it poorly (without the
  // minimum likelihood: never), while the known actions before it stay regular.
  const RecognitionModel model = trainModel({test::scriptedSequence(4, 1, 1)}, TrainingOptions{});
  const TrainingSequence s = test::scriptedSequence(3, 1, 42);
  RecognitionOptions o;
  o.unknown_threshold = 1.0;
  o.confirm_transfer_steps = 0;  // the transfers' own safety mode is another test's
  o.min_class_share = 0.0;       // and safety while it cannot decide
  Recogniser r(model, model.task, s.up, o);
  const Segment& interruption = s.labels[7];
  ASSERT_EQ(interruption.action, "unknown");
  int safety_inside = 0, safety_before = 0;
  for (size_t i = 0; i < s.frames.size(); ++i) {
    const RecognitionFrame f = r.step(s.frames[i], s.times_s[i], {{7, s.points[i]}});
    const int frame = s.frames[i];
    if (frame >= interruption.begin_frame && frame <= interruption.end_frame) safety_inside += f.safety;
    if (frame >= 2 * model.window && frame < interruption.begin_frame) safety_before += f.safety;
  }
  EXPECT_GT(safety_inside, (interruption.end_frame - interruption.begin_frame + 1) / 2);
  EXPECT_LT(safety_before, 10);
}

TEST(Recogniser, RecognisesTheHeaviestClassEvenWhenItsWeightIsSpreadOverItsStates) {
  // Classes: 0 unknown, 1 transfer, 2 fasten, 3 wipe. Three transfer states of 0.2 each (0.6 in
  // all) against one fasten state of 0.3: transfer is recognised, in its heaviest state.
  std::vector<HmmState> states(5);
  for (int i : {0, 1, 2}) states[i].class_index = 1;
  states[3].class_index = 2;
  states[4].class_index = 3;
  EXPECT_EQ(recognisedState(states, {0.2, 0.2, 0.2, 0.3, 0.1}), 0);
  EXPECT_EQ(recognisedState(states, {0.1, 0.25, 0.2, 0.3, 0.1}), 1);
  // With the transfer's weight at 0.25 in all, fasten's single state is the heaviest class.
  EXPECT_EQ(recognisedState(states, {0.05, 0.15, 0.05, 0.3, 0.1}), 3);
  EXPECT_EQ(recognisedState(states, {0.05, 0.05, 0.05, 0.1, 0.5}), 4);
}

TEST(Recogniser, ATransferHeadsForTheActionItLeadsTo) {
  RecognitionOptions o;  // tolerance 0 mm, softness 15 mm
  const Eigen::Vector3d to(300, 0, 2500);
  auto line = [](double from_x, double to_x) {
    Trajectory t;
    for (int i = 0; i < 8; ++i) t.push_back(Eigen::Vector3d(from_x + (to_x - from_x) * i / 7.0, 0, 2500));
    return t;
  };
  EXPECT_NEAR(destinationFactor(line(0, 0), to, o), 0.5, 1e-12);  // still: no evidence either way
  EXPECT_NEAR(destinationFactor(line(0, 15), to, o), 1.0 / (1.0 + std::exp(-1.0)), 1e-12);
  o.destination_tolerance_mm = 20.0;
  EXPECT_GT(destinationFactor(line(0, 150), to, o), 0.999);                                        // 150 mm nearer
  EXPECT_NEAR(destinationFactor(line(0, 0), to, o), 1.0 / (1.0 + std::exp(-20.0 / 15.0)), 1e-12);  // still
  EXPECT_NEAR(destinationFactor(line(0, -20), to, o), 0.5, 1e-12);                                 // the tolerance
  EXPECT_LT(destinationFactor(line(0, -150), to, o), 1e-3);                                        // the wrong way
  o.destination_softness_mm = 0.0;
  EXPECT_EQ(destinationFactor(line(0, -150), to, o), 1.0);  // off
}

TEST(Recogniser, AWorkingActionIsDoneWithinItsReach) {
  RecognitionOptions o;  // margin 40 mm, softness 30 mm
  const Eigen::Vector3d at(300, 0, 2500);
  // A window that ends `d` mm from the location (its last two points 10 mm either side).
  auto endingAt = [&](double d) {
    Trajectory t(6, at);
    t.push_back(at + Eigen::Vector3d(d - 10, 0, 0));
    t.push_back(at + Eigen::Vector3d(d + 10, 0, 0));
    return t;
  };
  EXPECT_GT(reachFactor(endingAt(0), at, 120, o), 0.99);
  EXPECT_NEAR(reachFactor(endingAt(160), at, 120, o), 0.5, 1e-12);  // at reach + margin
  EXPECT_NEAR(reachFactor(endingAt(190), at, 120, o), 1.0 / (1.0 + std::exp(1.0)), 1e-12);
  EXPECT_LT(reachFactor(endingAt(400), at, 120, o), 1e-3);  // the hand has left: only the end counts
  EXPECT_EQ(reachFactor(endingAt(400), at, 0, o), 1.0);     // no reach learned
  o.reach_softness_mm = 0.0;
  EXPECT_EQ(reachFactor(endingAt(400), at, 120, o), 1.0);  // off
}

TEST(Recogniser, RefusesASequenceWhoseTaskIsNotTheModels) {
  const RecognitionModel model = trainModel({test::scriptedSequence(4, 1, 1)}, TrainingOptions{});
  Task other = model.task;
  other.cycle = {"fasten", "wipe"};
  EXPECT_THROW(Recogniser(model, other, Eigen::Vector3d(0, -1, 0), RecognitionOptions{}), triact::Error);
}

TEST(RecognitionModel, SavesAndLoadsAndRejectsAnotherVersion) {
  const RecognitionModel model = trainModel({test::scriptedSequence(4, 1, 1)}, TrainingOptions{});
  test::TempDir dir;
  saveModel(dir.file("model"), model);
  const RecognitionModel loaded = loadModel(dir.file("model"));
  ASSERT_EQ(loaded.states.size(), model.states.size());
  EXPECT_EQ(loaded.states[0].name, "wipe");
  EXPECT_EQ(loaded.states[1].name, "transfer:wipe>fasten");
  EXPECT_NEAR(loaded.states[0].duration_s, model.states[0].duration_s, 1e-9);
  EXPECT_GT(model.states[0].reach_mm, 0.0);
  EXPECT_NEAR(loaded.states[0].reach_mm, model.states[0].reach_mm, 0.051);  // written to 0.1 mm
  EXPECT_EQ(loaded.states[1].reach_mm, 0.0);
  EXPECT_EQ(loaded.references.size(), model.references.size());
  // The loaded classifiers give the same discriminant.
  Window w;
  for (int i = 0; i < model.window; ++i) w.points.push_back(Eigen::Vector3d(300 + 10 * i, 0, 2500)), w.times.push_back(i / 14.0);
  const auto a = model.classifiers.discriminant(w, model.task, {0, -1, 0});
  const auto b = loaded.classifiers.discriminant(w, loaded.task, {0, -1, 0});
  for (size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-9);
  // Another version is refused with a message naming the file.
  std::string json = test::readText(dir.file("model/model.json"));
  const std::string version = "\"version\": " + std::to_string(kModelVersion);
  ASSERT_NE(json.find(version), std::string::npos);
  json.replace(json.find(version), version.size(), "\"version\": 7");
  test::writeText(dir.file("model/model.json"), json);
  try {
    loadModel(dir.file("model"));
    FAIL() << "loaded a model of version 7";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("model.json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("version"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace triact

namespace triact {
namespace {

// The built-in model that `triact run` uses by default must load with this code (features,
// format) and fit the default task.
TEST(RecognitionModel, TheBuiltInModelLoadsAndFitsTheDefaultTask) {
  const RecognitionModel m = loadModel(std::string(TRIACT_SOURCE_DIR) + "/resources/model");
  EXPECT_EQ(m.task.cycle, Task::defaultTask().cycle);
  EXPECT_EQ(m.classNames(), Task::defaultTask().classNames());
  EXPECT_EQ(m.states.size(), 2 * m.task.cycle.size());
  EXPECT_GE(m.references.size(), m.states.size());
}

}  // namespace
}  // namespace triact
