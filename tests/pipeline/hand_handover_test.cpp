#include <gtest/gtest.h>

#include "core/pipeline/run_controller.h"
#include "tests/support/temp_dir.h"

namespace triact {
namespace {

RecognitionFrame recognised(const std::string& action, int track, bool safety = false) {
  RecognitionFrame r;
  r.safety = safety;
  r.action = action;
  r.track_id = track;
  return r;
}

// The hand (track 1) goes to track 7 after 3 steps in a row of a working action recognised on
// it in regular mode, and only then.
TEST(HandHandover, AfterThatManyStepsOfAWorkingActionOnOneOtherTrack) {
  HandHandover handover(3);
  EXPECT_FALSE(handover.update(recognised("screw", 7), 1));
  EXPECT_FALSE(handover.update(recognised("screw", 7), 1));
  EXPECT_EQ(handover.update(recognised("plug", 7), 1), 7);
  // It starts over.
  EXPECT_FALSE(handover.update(recognised("plug", 7), 1));
  EXPECT_FALSE(handover.update(recognised("plug", 7), 1));
  EXPECT_EQ(handover.update(recognised("plug", 7), 1), 7);
}

TEST(HandHandover, NotForTheHandsOwnTrackATransferUnknownSafetyModeOrAnotherTrack) {
  HandHandover handover(2);
  for (int i = 0; i < 5; ++i) EXPECT_FALSE(handover.update(recognised("screw", 1), 1));  // the hand's own
  for (int i = 0; i < 5; ++i) EXPECT_FALSE(handover.update(recognised("transfer", 7), 1));
  for (int i = 0; i < 5; ++i) EXPECT_FALSE(handover.update(recognised("unknown", 7), 1));
  for (int i = 0; i < 5; ++i) EXPECT_FALSE(handover.update(recognised("screw", 7, true), 1));  // safety mode
  for (int i = 0; i < 5; ++i) EXPECT_FALSE(handover.update(recognised("screw", -1), 1));       // no track
  // Each of these breaks a run: one step, then something else, never two in a row.
  for (const auto& other : {recognised("transfer", 7), recognised("screw", 7, true), recognised("screw", 1),
                            recognised("screw", 8)}) {
    EXPECT_FALSE(handover.update(recognised("screw", 7), 1));
    EXPECT_FALSE(handover.update(other, 1));
  }
  // Two different tracks take turns: neither has two steps in a row.
  for (int i = 0; i < 6; ++i) EXPECT_FALSE(handover.update(recognised("screw", 7 + i % 2), 1));
  EXPECT_EQ(handover.update(recognised("screw", 8), 1), 8);  // 8 twice in a row (the last one above)
}

TEST(HandHandover, ZeroStepsIsOff) {
  HandHandover handover(0);
  for (int i = 0; i < 20; ++i) EXPECT_FALSE(handover.update(recognised("screw", 7), 1));
}

// Within 100 mm of a location, the hand over 200 mm from all for `steps` frames, at most 600 mm.
PipelineOptions arrivalOptions(int steps) {
  PipelineOptions options;
  options.arrival_handover_mm = 100.0;
  options.arrival_handover_far_mm = 200.0;
  options.arrival_handover_max_mm = 600.0;
  options.arrival_handover_steps = steps;
  return options;
}

// Action locations at x = 0 and x = 1000 (z = 3000).
Task arrivalTask() {
  Task task;
  task.actions = {{"screw", Eigen::Vector3d(0, 0, 3000)}, {"plug", Eigen::Vector3d(1000, 0, 3000)}};
  task.cycle = {"screw", "plug"};
  return task;
}

Track trackAt(int id, double x, double y = 0.0) {
  Track t;
  t.id = id;
  t.ellipsoid.center = Eigen::Vector3d(x, y, 3000.0);
  return t;
}

// Action locations at x = 0 and x = 1000 (z = 3000). The hand (track 1) sits at x = 500, 500 mm
// from both, with stage 3 in safety mode: after 3 such frames it looks lost, and the next track
// to come within 100 mm of a location for the first time gets it.
TEST(ArrivalHandover, ToATrackFirstArrivingAtAnActionLocationWhileTheHandLooksLost) {
  ArrivalHandover arrival(arrivalOptions(3), arrivalTask());
  const RecognitionFrame safety = recognised("unknown", 1, true);
  // Track 5 is at a location from the start: it never "arrives" (the other hand at rest there).
  for (int i = 0; i < 3; ++i) EXPECT_FALSE(arrival.update({trackAt(1, 500), trackAt(5, 1000)}, 1, safety));
  // Track 7 comes towards location 0: at 150 mm not yet, at 50 mm it has arrived.
  EXPECT_FALSE(arrival.update({trackAt(1, 500), trackAt(5, 1000), trackAt(7, 150)}, 1, safety));
  EXPECT_EQ(arrival.update({trackAt(1, 500), trackAt(5, 1000), trackAt(7, 50)}, 1, safety), 7);
  // The tracker did not take it (the hand is still track 1: 7 was too near its palm): the hand
  // still looks lost, and the next track to arrive gets it at once.
  EXPECT_EQ(arrival.update({trackAt(1, 500), trackAt(8, 40)}, 1, safety), 8);
  // Taken: the hand's track (8) at a location is not lost. Lost again, it counts afresh: track
  // 9 arrives too soon and does not arrive again; track 10, after 3 frames, does.
  EXPECT_FALSE(arrival.update({trackAt(8, 40)}, 8, recognised("screw", 8)));
  EXPECT_FALSE(arrival.update({trackAt(8, 500), trackAt(9, 960)}, 8, safety));
  EXPECT_FALSE(arrival.update({trackAt(8, 500), trackAt(9, 300)}, 8, safety));
  EXPECT_FALSE(arrival.update({trackAt(8, 500), trackAt(9, 960)}, 8, safety));
  EXPECT_EQ(arrival.update({trackAt(8, 500), trackAt(9, 960), trackAt(10, 40)}, 8, safety), 10);
}

TEST(ArrivalHandover, NotWhileTheHandIsNearALocationInRegularModeOrTheArrivalIsTooFar) {
  const PipelineOptions options = arrivalOptions(2);
  const Task locations = arrivalTask();
  const RecognitionFrame safety = recognised("unknown", 1, true);
  {  // The hand 150 mm from a location: not lost, however long.
    ArrivalHandover arrival(options, locations);
    for (int i = 0; i < 5; ++i) EXPECT_FALSE(arrival.update({trackAt(1, 850)}, 1, safety));
    EXPECT_FALSE(arrival.update({trackAt(1, 850), trackAt(7, 30)}, 1, safety));
  }
  {  // Regular mode: stage 3 recognises an action, the hand is not lost.
    ArrivalHandover arrival(options, locations);
    for (int i = 0; i < 5; ++i) EXPECT_FALSE(arrival.update({trackAt(1, 500)}, 1, recognised("screw", 1)));
    EXPECT_FALSE(arrival.update({trackAt(1, 500), trackAt(7, 30)}, 1, recognised("screw", 1)));
  }
  {  // Safety mode with a known action recognised (the class not clearly ahead): not lost.
    ArrivalHandover arrival(options, locations);
    for (int i = 0; i < 5; ++i) EXPECT_FALSE(arrival.update({trackAt(1, 500)}, 1, recognised("plug", 1, true)));
    EXPECT_FALSE(arrival.update({trackAt(1, 500), trackAt(7, 30)}, 1, recognised("plug", 1, true)));
  }
  {  // One regular frame starts the count over.
    ArrivalHandover arrival(options, locations);
    EXPECT_FALSE(arrival.update({trackAt(1, 500)}, 1, safety));
    EXPECT_FALSE(arrival.update({trackAt(1, 500)}, 1, recognised("screw", 1)));
    EXPECT_FALSE(arrival.update({trackAt(1, 500), trackAt(7, 30)}, 1, safety));
  }
  {  // The arrival 700 mm from the hand: farther than arrival_handover_max_mm.
    ArrivalHandover arrival(options, locations);
    for (int i = 0; i < 3; ++i) EXPECT_FALSE(arrival.update({trackAt(1, 500, 500)}, 1, safety));
    EXPECT_FALSE(arrival.update({trackAt(1, 500, 500), trackAt(7, 1000)}, 1, safety));
  }
  {  // Off (0), and without a hand.
    PipelineOptions off = options;
    off.arrival_handover_mm = 0.0;
    ArrivalHandover arrival(off, locations);
    for (int i = 0; i < 3; ++i) EXPECT_FALSE(arrival.update({trackAt(1, 500)}, 1, safety));
    EXPECT_FALSE(arrival.update({trackAt(1, 500), trackAt(7, 30)}, 1, safety));
    ArrivalHandover no_hand(options, locations);
    for (int i = 0; i < 3; ++i) EXPECT_FALSE(no_hand.update({}, -1, safety));
    EXPECT_FALSE(no_hand.update({trackAt(7, 30)}, -1, safety));
  }
}

// A run's options.yaml against the options a run would track with now: each stage 1-2 option
// it has otherwise is named; one it does not have (the run is older than the option) counts
// as what runs did before the option existed: its default, or for an option whose default
// changed since it was added its first one (hand_max_recede_speed_mm_s: added off, at 3000;
// hand_rebirth_mm: added on, but runs before it had none of it, as at 0).
TEST(RunOptions, TheTrackingOptionsARunHadOtherwiseAreNamedAMissingOneIsAtItsFirstDefault) {
  test::TempDir dir;
  const PipelineOptions defaults;
  const std::string text = runOptionsYaml({}, defaults, "seq");
  const auto without = [&](const std::string& key) {
    const size_t at = text.find("\n   " + key + ": ");
    EXPECT_NE(at, std::string::npos) << key << " in " << text;
    return at == std::string::npos ? text : text.substr(0, at) + text.substr(text.find('\n', at + 1));
  };
  test::writeText(dir.file("same.yaml"), text);
  test::writeText(dir.file("no_fraction.yaml"), without("hand_still_fraction"));
  test::writeText(dir.file("no_recede.yaml"), without("hand_max_recede_speed_mm_s"));
  test::writeText(dir.file("no_rebirth.yaml"), without("hand_rebirth_mm"));
  EXPECT_TRUE(trackingOptionsChanged(dir.file("same.yaml"), defaults).empty());
  EXPECT_TRUE(trackingOptionsChanged(dir.file("no_fraction.yaml"), defaults).empty());
  EXPECT_EQ(trackingOptionsChanged(dir.file("no_recede.yaml"), defaults),
            std::vector<std::string>{"tracker.hand_max_recede_speed_mm_s: not set (now 1500)"});
  EXPECT_EQ(trackingOptionsChanged(dir.file("no_rebirth.yaml"), defaults),
            std::vector<std::string>{"tracker.hand_rebirth_mm: not set (now 200)"});
  PipelineOptions off = defaults;
  off.tracker.hand_rebirth_mm = 0.0;
  EXPECT_TRUE(trackingOptionsChanged(dir.file("no_rebirth.yaml"), off).empty());
  PipelineOptions now = defaults;
  now.tracker.hand_max_recede_speed_mm_s = 3000.0;
  now.tracker.hand_sigma_mm = 50.0;
  now.tracker.hand_still_fraction = 0.9;
  EXPECT_EQ(trackingOptionsChanged(dir.file("no_recede.yaml"), now),
            (std::vector<std::string>{"tracker.hand_sigma_mm: 45 (now 50)",
                                      "tracker.hand_still_fraction: 0.5 (now 0.9)"}));  // by name
  EXPECT_EQ(trackingOptionsChanged(dir.file("no_fraction.yaml"), now),
            (std::vector<std::string>{"tracker.hand_max_recede_speed_mm_s: 1500 (now 3000)",
                                      "tracker.hand_sigma_mm: 45 (now 50)",
                                      "tracker.hand_still_fraction: not set (now 0.9)"}));
}

}  // namespace
}  // namespace triact
