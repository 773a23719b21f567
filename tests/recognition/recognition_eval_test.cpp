#include "core/eval/recognition_eval.h"

#include <gtest/gtest.h>

namespace triact {
namespace {

// Frames at 100 ms.
std::map<int, double> times(int n) {
  std::map<int, double> t;
  for (int f = 0; f < n; ++f) t[f] = 100.0 * f;
  return t;
}

TEST(RecognitionScoring, CountsOneOfEachErrorAndADuplicate) {
  RecognitionInput in;
  in.time_ms = times(200);
  in.truth = {{0, 19, "screw"},   {20, 29, "transfer"},  {30, 59, "clean"},     {60, 69, "transfer"}, {70, 99, "plug"},
              {100, 109, "transfer"}, {110, 139, "screw"}, {140, 149, "transfer"}, {150, 179, "clean"}};
  in.recognised = {
      {2, 12, "screw"},  {13, 21, "screw"},  // one true screw seen twice: a duplicate
      {22, 29, "transfer"},
      {30, 59, "plug"},  // the clean seen as plug: a substitution
      {60, 69, "transfer"}, {70, 84, "plug"},
      {85, 99, "unknown"},  // an insertion
      {100, 109, "transfer"},
      {110, 149, "screw"},  // the transfer 140-149 is missed: a deletion
      {150, 179, "clean"},
  };
  std::map<std::string, ClassScore> c;
  alignSegments(in.truth, in.recognised, in.time_ms, c);
  EXPECT_EQ(c["screw"].total, 2);
  EXPECT_EQ(c["screw"].correct, 2);
  EXPECT_EQ(c["screw"].duplicates, 1);
  EXPECT_EQ(c["screw"].insertions, 0);
  EXPECT_EQ(c["clean"].total, 2);
  EXPECT_EQ(c["clean"].correct, 1);
  EXPECT_EQ(c["clean"].substitutions, 1);
  EXPECT_EQ(c["unknown"].insertions, 1);
  EXPECT_EQ(c["unknown"].total, 0);
  EXPECT_EQ(c["transfer"].total, 4);
  EXPECT_EQ(c["transfer"].correct, 3);
  EXPECT_EQ(c["transfer"].deletions, 1);
  EXPECT_EQ(c["plug"].correct, 1);
  EXPECT_EQ(c["plug"].substitutions + c["plug"].insertions + c["plug"].deletions, 0);
  EXPECT_DOUBLE_EQ(c["transfer"].rr(), 3.0 / 4.0);
  EXPECT_DOUBLE_EQ(c["transfer"].wer(), 1.0 / 4.0);
  EXPECT_DOUBLE_EQ(c["clean"].wer(), 1.0 / 2.0);
  EXPECT_DOUBLE_EQ(c["screw"].wer(), 0.0);
  // Offsets of the matched plug: begins on time, ends 1.5 s early.
  ASSERT_EQ(c["plug"].begin_offsets_ms.size(), 1u);
  EXPECT_DOUBLE_EQ(c["plug"].begin_offsets_ms[0], 0.0);
  EXPECT_DOUBLE_EQ(c["plug"].end_offsets_ms[0], -1500.0);
}

// Of the alignments with the fewest edits, the one whose matches lie nearest in time: of two
// cleans recognised on one true clean (an unknown between them), the one that begins with it is
// the match, not the one that ends with it 4 s later (as the edits alone had it); the unknown
// recognised on the interruption is matched, the one inside the clean is the insertion.
TEST(RecognitionScoring, AnAlignmentMatchesTheSegmentNearestInTime) {
  const auto t = times(200);
  const std::vector<Segment> truth = {{0, 9, "transfer"}, {10, 29, "unknown"}, {30, 39, "transfer"}, {40, 99, "clean"}};
  const std::vector<Segment> rec = {{0, 9, "transfer"}, {11, 31, "unknown"}, {32, 39, "transfer"},
                                    {40, 69, "clean"},  {70, 79, "unknown"}, {80, 99, "clean"}};
  std::map<std::string, ClassScore> c;
  EXPECT_EQ(alignSegments(truth, rec, t, c), 2);  // the later unknown and one clean inserted
  ASSERT_EQ(c["unknown"].begin_offsets_ms.size(), 1u);
  EXPECT_DOUBLE_EQ(c["unknown"].begin_offsets_ms[0], 100.0);
  EXPECT_DOUBLE_EQ(c["unknown"].end_offsets_ms[0], 200.0);
  EXPECT_EQ(c["unknown"].insertions, 1);
  EXPECT_EQ(c["unknown"].duplicates, 0);
  ASSERT_EQ(c["transfer"].begin_offsets_ms.size(), 2u);
  EXPECT_DOUBLE_EQ(c["transfer"].begin_offsets_ms[1], 200.0);
  ASSERT_EQ(c["clean"].begin_offsets_ms.size(), 1u);
  EXPECT_DOUBLE_EQ(c["clean"].begin_offsets_ms[0], 0.0);  // the first clean is the match
  EXPECT_DOUBLE_EQ(c["clean"].end_offsets_ms[0], -3000.0);
  EXPECT_EQ(c["clean"].insertions, 1);  // not next to the match: no duplicate
}

TEST(RecognitionScoring, FrameAccuracyEditScoreF1AndSafety) {
  RecognitionInput in;
  in.time_ms = times(100);
  in.truth = {{0, 49, "screw"}, {50, 59, "unknown"}, {60, 99, "plug"}};
  in.recognised = {{0, 49, "screw"}, {50, 54, "unknown"}, {55, 99, "plug"}};
  for (int f = 0; f < 100; ++f) in.safety[f] = f >= 52 && f <= 54;
  const RecognitionScore s = scoreRecognition({in}, {"unknown", "screw", "plug"});
  EXPECT_EQ(s.frames, 100);
  EXPECT_EQ(s.frames_correct, 95);  // frames 55-59 are unknown, recognised as plug
  EXPECT_DOUBLE_EQ(s.edit_score, 100.0);
  // IoU: screw 1, unknown 5/10, plug 40/45: all three at 10% and 25% and 50%.
  EXPECT_DOUBLE_EQ(s.f1[0], 100.0);
  EXPECT_DOUBLE_EQ(s.f1[2], 100.0);
  EXPECT_EQ(s.unknowns.size(), 1u);
  EXPECT_EQ(s.unknownInSafety(), 1);
  ASSERT_EQ(s.safetyLatenciesMs().size(), 1u);
  EXPECT_DOUBLE_EQ(s.safetyLatenciesMs()[0], 200.0);
  EXPECT_NE(formatRecognitionScore(s).find("screw"), std::string::npos);
  EXPECT_EQ(s.toJson()["classes"].size(), 3u);
}

TEST(RecognitionScoring, ListsEveryUnknownSegmentAndTheDeletedLastSegments) {
  // Two sequences: in "a" safety comes 300 ms into the interruption, in "b" never; b's last
  // true segment (a plug cut short by the recording's end) is not recognised.
  RecognitionInput a, b;
  a.name = "a", b.name = "b";
  a.time_ms = b.time_ms = times(100);
  a.truth = {{0, 49, "screw"}, {50, 69, "unknown"}, {70, 99, "plug"}};
  a.recognised = {{0, 52, "screw"}, {53, 69, "unknown"}, {70, 99, "plug"}};
  b.truth = {{0, 39, "screw"}, {40, 59, "unknown"}, {60, 94, "screw"}, {95, 99, "plug"}};
  b.recognised = {{0, 99, "screw"}};
  for (int f = 0; f < 100; ++f) a.safety[f] = f >= 53 && f <= 69, b.safety[f] = false;
  const RecognitionScore s = scoreRecognition({a, b}, {"unknown", "screw", "plug"});
  ASSERT_EQ(s.unknowns.size(), 2u);
  EXPECT_EQ(s.unknowns[0].sequence, "a");
  EXPECT_EQ(s.unknowns[0].begin_frame, 50);
  EXPECT_TRUE(s.unknowns[0].safety);
  EXPECT_DOUBLE_EQ(s.unknowns[0].latency_ms, 300.0);
  EXPECT_EQ(s.unknowns[1].sequence, "b");
  EXPECT_FALSE(s.unknowns[1].safety);
  // b: screw matched, the unknown and the second screw deleted (or one substituted), the last
  // plug deleted: a last-segment deletion of plug, none of screw.
  EXPECT_EQ(s.per_class.at("plug").deletions, 1);
  EXPECT_EQ(s.per_class.at("plug").last_segment_deletions, 1);
  EXPECT_EQ(s.per_class.at("screw").last_segment_deletions, 0);
  EXPECT_EQ(s.per_class.at("unknown").last_segment_deletions, 0);
  const auto j = s.toJson();
  ASSERT_EQ(j["unknown"].size(), 2u);
  EXPECT_EQ(j["unknown"][0]["latency_ms"].get<double>(), 300.0);
  EXPECT_TRUE(j["unknown"][1]["latency_ms"].is_null());
  EXPECT_EQ(j["classes"][2]["last_segment_deletions"].get<int>(), 1);
  // Each sequence's share: a has no edit and 3 of its 100 frames wrong (50-52); b 3 edits
  // (its 4 true segments against 1) and its 25 unknown and plug frames wrong.
  ASSERT_EQ(s.sequences.size(), 2u);
  EXPECT_EQ(s.sequences[0].name, "a");
  EXPECT_EQ(s.sequences[0].edits, 0);
  EXPECT_DOUBLE_EQ(s.sequences[0].frameAccuracy(), 0.97);
  EXPECT_EQ(s.sequences[1].edits, 3);
  EXPECT_EQ(s.sequences[1].true_segments, 4);
  EXPECT_DOUBLE_EQ(s.sequences[1].frameAccuracy(), 0.75);
  ASSERT_EQ(j["sequences"].size(), 2u);
  EXPECT_EQ(j["sequences"][1]["sequence"], "b");
  EXPECT_EQ(j["sequences"][1]["edits"].get<int>(), 3);
  EXPECT_DOUBLE_EQ(j["sequences"][0]["frame_accuracy"].get<double>(), 0.97);
  // The text names the one never put into safety mode first, then the slowest.
  const std::string text = formatRecognitionScore(s);
  EXPECT_NE(text.find("slowest: b frames 40-59 never, a frames 50-69 300 ms"), std::string::npos) << text;
  // ... and the sequences with edits, the most first (a has none).
  EXPECT_NE(text.find("most edits (S + D + I): b 3 of 4 segments (frame accuracy 75.0%)\n"), std::string::npos) << text;
  EXPECT_NE(text.find("deletions of a sequence's last segment (the recording may end before a window of it): plug 1"),
            std::string::npos)
      << text;
}

// A safety mode entered for a frame and left again stops no robot: the held latency is that
// of the first run in safety mode lasting kSafetyHeldMs (500 ms: 5 frames here) or to the
// segment's end. And what safety costs: the known actions' frames in safety mode.
TEST(RecognitionScoring, SafetyCountsAsHeldOnlyWhenItLastsAndItsCostOnKnownActionsIsCounted) {
  RecognitionInput a;
  a.name = "a";
  a.time_ms = times(100);
  a.truth = {{0, 29, "screw"}, {30, 39, "transfer"}, {40, 69, "unknown"}, {70, 99, "plug"}};
  a.recognised = {{0, 29, "screw"}, {30, 43, "transfer"}, {44, 69, "unknown"}, {70, 99, "plug"}};
  // Safety: the first 2 frames of the transfer (30, 31), a blip at 41, 44-46, then 50-69;
  // and the first frame of the plug.
  for (int f = 0; f < 100; ++f)
    a.safety[f] = f == 30 || f == 31 || f == 41 || (f >= 44 && f <= 46) || (f >= 50 && f <= 70);
  const RecognitionScore s = scoreRecognition({a}, {"unknown", "transfer", "screw", "plug"});
  ASSERT_EQ(s.unknowns.size(), 1u);
  EXPECT_DOUBLE_EQ(s.unknowns[0].latency_ms, 100.0);  // first entered at 41
  EXPECT_TRUE(s.unknowns[0].held);
  EXPECT_DOUBLE_EQ(s.unknowns[0].held_latency_ms, 1000.0);  // held from 50
  EXPECT_EQ(s.known_frames, 70);
  EXPECT_EQ(s.known_frames_in_safety, 3);  // 30, 31, 70
  EXPECT_EQ(s.transfer_frames, 10);
  EXPECT_EQ(s.transfer_frames_in_safety, 2);
  // Safety to the segment's end counts as held however short: from 66 of 40-69.
  RecognitionInput b = a;
  for (int f = 0; f < 100; ++f) b.safety[f] = f >= 66 && f <= 69;
  const RecognitionScore t = scoreRecognition({b}, {"unknown", "transfer", "screw", "plug"});
  EXPECT_TRUE(t.unknowns[0].held);
  EXPECT_DOUBLE_EQ(t.unknowns[0].held_latency_ms, 2600.0);
  // Only blips: entered, never held.
  RecognitionInput c = a;
  for (int f = 0; f < 100; ++f) c.safety[f] = f == 45 || f == 55 || f == 65;
  const RecognitionScore u = scoreRecognition({c}, {"unknown", "transfer", "screw", "plug"});
  EXPECT_TRUE(u.unknowns[0].safety);
  EXPECT_FALSE(u.unknowns[0].held);
  const auto j = u.toJson();
  EXPECT_TRUE(j["unknown"][0]["held_latency_ms"].is_null());
  EXPECT_EQ(j["unknown_held_in_safety"].get<int>(), 0);
  const std::string text = formatRecognitionScore(u);
  EXPECT_NE(text.find("slowest: a frames 40-69 never held"), std::string::npos) << text;
  EXPECT_NE(text.find("safety mode on known actions: 0.0% of their frames (transfer 0.0%)"), std::string::npos) << text;
  // Without interruptions there is nothing to time (no "0 of 0, latency 0 ms").
  RecognitionInput d = a;
  d.truth = {{0, 29, "screw"}, {30, 99, "plug"}};
  const std::string none = formatRecognitionScore(scoreRecognition({d}, {"unknown", "transfer", "screw", "plug"}));
  EXPECT_NE(none.find("safety mode on unknown segments: the ground truth has none"), std::string::npos) << none;
  EXPECT_EQ(none.find("held for"), std::string::npos) << none;
}

// Once in safety mode, regular frames before the interruption ends count against it: a robot
// would move again while the person still does something unknown.
TEST(RecognitionScoring, SafetyModeLeftDuringAnInterruptionIsCounted) {
  RecognitionInput a;
  a.name = "a";
  a.time_ms = times(100);
  a.truth = {{0, 39, "screw"}, {40, 69, "unknown"}, {70, 99, "plug"}};
  a.recognised = a.truth;
  // Safety at 41, 44-46 and 50-69 (entered at 41; regular at 42, 43, 47, 48, 49), and at 30
  // (before the segment: not counted).
  for (int f = 0; f < 100; ++f) a.safety[f] = f == 30 || f == 41 || (f >= 44 && f <= 46) || (f >= 50 && f <= 69);
  const RecognitionScore s = scoreRecognition({a}, {"unknown", "screw", "plug"});
  ASSERT_EQ(s.unknowns.size(), 1u);
  EXPECT_EQ(s.unknowns[0].frames_after_entry, 29);  // 41-69
  EXPECT_EQ(s.unknowns[0].regular_after_entry, 5);
  EXPECT_EQ(s.unknownLeftSafety(), 1);
  const auto j = s.toJson();
  EXPECT_EQ(j["unknown_left_safety"].get<int>(), 1);
  EXPECT_EQ(j["unknown_regular_frames_after_entry"].get<int>(), 5);
  EXPECT_EQ(j["unknown"][0]["regular_after_entry"].get<int>(), 5);
  const std::string text = formatRecognitionScore(s);
  EXPECT_NE(text.find("left again before the segment's end: 1 of 1, regular mode in 5 of the 29 frames"),
            std::string::npos)
      << text;
  // Held from its entry to its end: never left. Never entered: nothing after an entry.
  RecognitionInput b = a;
  for (int f = 0; f < 100; ++f) b.safety[f] = f >= 45 && f <= 69;
  const RecognitionScore t = scoreRecognition({b}, {"unknown", "screw", "plug"});
  EXPECT_EQ(t.unknowns[0].frames_after_entry, 25);
  EXPECT_EQ(t.unknowns[0].regular_after_entry, 0);
  EXPECT_EQ(t.unknownLeftSafety(), 0);
  RecognitionInput c = a;
  for (int f = 0; f < 100; ++f) c.safety[f] = false;
  const RecognitionScore u = scoreRecognition({c}, {"unknown", "screw", "plug"});
  EXPECT_EQ(u.unknowns[0].frames_after_entry, 0);
  EXPECT_EQ(u.unknownLeftSafety(), 0);
}

}  // namespace
}  // namespace triact
