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
