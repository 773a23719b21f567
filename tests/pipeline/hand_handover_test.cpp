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

// A run's options.yaml against the options a run would track with now: each stage 1-2 option
// it has otherwise is named; one it does not have (the run is older than the option) counts
// as at the option's default, which is what runs did before it existed.
TEST(RunOptions, TheTrackingOptionsARunHadOtherwiseAreNamedAMissingOneIsAtItsDefault) {
  test::TempDir dir;
  const PipelineOptions defaults;
  std::string text = runOptionsYaml({}, defaults, "seq");
  const std::string key = "\n   hand_max_recede_speed_mm_s: ";
  const size_t at = text.find(key);
  ASSERT_NE(at, std::string::npos) << text;
  const std::string older = text.substr(0, at) + text.substr(text.find('\n', at + 1));
  test::writeText(dir.file("older.yaml"), older);
  test::writeText(dir.file("same.yaml"), text);
  EXPECT_TRUE(trackingOptionsChanged(dir.file("same.yaml"), defaults).empty());
  EXPECT_TRUE(trackingOptionsChanged(dir.file("older.yaml"), defaults).empty());
  PipelineOptions now = defaults;
  now.tracker.hand_max_recede_speed_mm_s = 1500.0;
  now.tracker.hand_sigma_mm = 50.0;
  EXPECT_EQ(trackingOptionsChanged(dir.file("older.yaml"), now),
            (std::vector<std::string>{"tracker.hand_max_recede_speed_mm_s: not set (now 1500)",
                                      "tracker.hand_sigma_mm: 45 (now 50)"}));  // by name
}

}  // namespace
}  // namespace triact
