#include "core/io/run_results.h"

#include <gtest/gtest.h>

#include "tests/support/expect_error.h"
#include "tests/support/temp_dir.h"

namespace triact {
namespace {

using test::TempDir;

// The files as writeRunResult writes them (core/pipeline/run_controller.cpp).
const char* kTracks =
    "frame,track_id,cx,cy,cz,theta,a,b,c\n"
    "0,1,10.5,-20,2500,0.25,60,40,50\n"
    "0,3,-300,100,2700,0,80,70,60\n"
    "1,1,12,-21,2490,0.3,61,41,50\n"
    "3,3,-290,101,2701,-0.1,80,70,60\n";
const char* kHand =
    "frame,track_id,x,y,z,reinit\n"
    "0,1,15,-10,2480,1\n"
    "1,1,16,-11,2481,0\n"
    "3,3,-280,95,2690,1\n";
const char* kRecognition =
    "frame,mode,action,track_id,p_unknown,p_transfer,p_screw1\n"
    "0,safety,unknown,-1,1,0,0\n"
    "1,regular,screw1,1,0.1,0.2,0.7\n";
const char* kSegments = "begin_frame,end_frame,action\n0,0,unknown\n1,3,screw1\n";

void writeStages12(const TempDir& dir) {
  test::writeText(dir.file("tracks.csv"), kTracks);
  test::writeText(dir.file("hand.csv"), kHand);
}

TEST(RunResults, ReadsTracksAndHandWithoutRecognition) {
  TempDir dir;
  EXPECT_FALSE(hasRunResults(dir.path()));
  writeStages12(dir);
  EXPECT_TRUE(hasRunResults(dir.path()));
  const RunResults r = readRunResults(dir.path());
  ASSERT_EQ(r.tracks.size(), 4u);
  EXPECT_EQ(r.tracks[0].track_id, 1);
  EXPECT_DOUBLE_EQ(r.tracks[0].ellipsoid.center.x(), 10.5);
  EXPECT_DOUBLE_EQ(r.tracks[0].ellipsoid.theta, 0.25);
  EXPECT_DOUBLE_EQ(r.tracks[0].ellipsoid.axes.y(), 40.0);
  ASSERT_EQ(r.hand.size(), 3u);
  EXPECT_TRUE(r.hand[0].reinit);
  EXPECT_FALSE(r.hand[1].reinit);
  EXPECT_DOUBLE_EQ(r.hand[2].wrist.z(), 2690.0);
  EXPECT_FALSE(r.hasRecognition());
  EXPECT_TRUE(r.segments.empty());

  auto [first, last] = r.tracksAt(0);
  ASSERT_EQ(last - first, 2);
  EXPECT_EQ(first[1].track_id, 3);
  auto none = r.tracksAt(2);
  EXPECT_EQ(none.first, none.second);
  EXPECT_EQ(r.tracksAt(3).second - r.tracksAt(3).first, 1);
  ASSERT_NE(r.handAt(3), nullptr);
  EXPECT_EQ(r.handAt(3)->track_id, 3);
  EXPECT_EQ(r.handAt(2), nullptr);
  EXPECT_EQ(r.recognitionAt(1), nullptr);
}

TEST(RunResults, ReadsRecognitionClassesFromTheHeaderAndSegments) {
  TempDir dir;
  writeStages12(dir);
  test::writeText(dir.file("recognition.csv"), kRecognition);
  test::writeText(dir.file("segments.csv"), kSegments);
  const RunResults r = readRunResults(dir.path());
  ASSERT_TRUE(r.hasRecognition());
  EXPECT_EQ(r.classes, (std::vector<std::string>{"unknown", "transfer", "screw1"}));
  ASSERT_EQ(r.recognition.size(), 2u);
  EXPECT_TRUE(r.recognition[0].safety);
  EXPECT_EQ(r.recognition[0].track_id, -1);
  ASSERT_NE(r.recognitionAt(1), nullptr);
  EXPECT_EQ(r.recognitionAt(1)->action, "screw1");
  EXPECT_EQ(r.recognitionAt(1)->likelihood, (std::vector<double>{0.1, 0.2, 0.7}));
  ASSERT_EQ(r.segments.size(), 2u);
  EXPECT_EQ(r.segments[1], (Segment{1, 3, "screw1"}));
}

TEST(RunResults, ABrokenLineIsAnErrorNamingFileAndLine) {
  TempDir dir;
  writeStages12(dir);
  test::writeText(dir.file("tracks.csv"), std::string(kTracks) + "4,1,1,2,x,0,1,1,1\n");
  EXPECT_ERROR_WITH(readRunResults(dir.path()), "tracks.csv:6:", "cz 'x' is not a number");
  test::writeText(dir.file("tracks.csv"), std::string(kTracks) + "2,1,1,2,3,0,1,1,1\n");
  EXPECT_ERROR_WITH(readRunResults(dir.path()), "tracks.csv:6:", "frame 2 is before frame 3");
  test::writeText(dir.file("tracks.csv"), std::string(kTracks) + "3,3,1,2,3,0,1,1,1\n");
  EXPECT_ERROR_WITH(readRunResults(dir.path()), "tracks.csv:6:", "track 3 has a second row");
  test::writeText(dir.file("tracks.csv"), std::string(kTracks) + "4,1,1,2,3,0,0,1,1\n");
  EXPECT_ERROR_WITH(readRunResults(dir.path()), "tracks.csv:6:", "a must be positive");
  writeStages12(dir);

  test::writeText(dir.file("hand.csv"), std::string(kHand) + "5,1,1,2,3,2\n");
  EXPECT_ERROR_WITH(readRunResults(dir.path()), "hand.csv:5:", "reinit '2'");
  test::writeText(dir.file("hand.csv"), std::string(kHand) + "3,1,1,2,3,0\n");
  EXPECT_ERROR_WITH(readRunResults(dir.path()), "hand.csv:5:", "frame 3 has a second row");
  test::writeText(dir.file("hand.csv"), std::string(kHand) + "5,1,1,2\n");
  EXPECT_ERROR_WITH(readRunResults(dir.path()), "hand.csv:5:", "expected 6 fields");
  writeStages12(dir);

  test::writeText(dir.file("recognition.csv"), std::string(kRecognition) + "2,regular,hammer,1,0,0,1\n");
  EXPECT_ERROR_WITH(readRunResults(dir.path()), "recognition.csv:4:", "action 'hammer'");
  test::writeText(dir.file("recognition.csv"), std::string(kRecognition) + "2,fast,screw1,1,0,0,1\n");
  EXPECT_ERROR_WITH(readRunResults(dir.path()), "recognition.csv:4:", "mode 'fast'");
  test::writeText(dir.file("recognition.csv"), "frame,mode,action,track_id,likelihood\n");
  EXPECT_ERROR_WITH(readRunResults(dir.path()), "recognition.csv:1:", "'likelihood' is not p_<class>");
  test::writeText(dir.file("recognition.csv"), kRecognition);

  test::writeText(dir.file("segments.csv"), std::string(kSegments) + "3,5,screw1\n");
  EXPECT_ERROR_WITH(readRunResults(dir.path()), "segments.csv:4:", "overlaps");
  test::writeText(dir.file("segments.csv"), std::string(kSegments) + "4,5,plug\n");
  EXPECT_ERROR_WITH(readRunResults(dir.path()), "segments.csv:4:", "action 'plug'");
}

// hand_trace.csv (`triact run --hand-trace`), when there is one, reads back what was written,
// to 0.1 mm (the axis to 1e-4); a broken line names the file, the line and the column.
TEST(RunResults, AHandTraceReadsBackWhatWasWrittenAndABrokenOneNamesItsLine) {
  TempDir dir;
  writeStages12(dir);
  EXPECT_TRUE(readRunResults(dir.path()).hand_trace.empty());
  HandTraceRecord t;
  t.frame = 1;
  t.track_id = 1;
  t.step.start = {15.04, -10.0, 2480.0};
  t.step.flow = {1.26, -2.0, 30.0};
  t.step.shift_found = true;
  t.step.shift = {20.0, -40.0, 2500.0};
  t.step.near_start = 42;
  t.step.held_still = true;
  t.step.speed_limited = true;
  t.step.palm = {16.0, -11.0, 2481.0};
  t.step.axis = Eigen::Vector3d(0.1, -0.9, 0.3).normalized();
  t.step.hidden_steps = 3;
  t.step.shift_residual_mm = 12.34;
  t.raw_wrist = {17.0, -80.0, 2490.0};
  t.wrist = {18.0, -85.0, 2495.0};
  HandTraceRecord u = t;
  u.frame = 3;
  u.track_id = 3;
  u.step.shift_found = u.step.held_still = u.step.speed_limited = false;
  u.step.probe = true;
  writeHandTraceCsv(dir.file("hand_trace.csv"), {t, u});
  const RunResults r = readRunResults(dir.path());
  ASSERT_EQ(r.hand_trace.size(), 2u);
  const HandTraceRecord& a = r.hand_trace[0];
  EXPECT_EQ(a.frame, 1);
  EXPECT_LT((a.step.start - t.step.start).norm(), 0.06);
  EXPECT_LT((a.step.flow - t.step.flow).norm(), 0.06);
  EXPECT_TRUE(a.step.shift_found);
  EXPECT_EQ(a.step.shift, t.step.shift);
  EXPECT_EQ(a.step.near_start, 42);
  EXPECT_FALSE(a.step.probe);
  EXPECT_TRUE(a.step.held_still);
  EXPECT_TRUE(a.step.speed_limited);
  EXPECT_EQ(a.step.palm, t.step.palm);
  EXPECT_LT((a.step.axis - t.step.axis).norm(), 1e-4);
  EXPECT_EQ(a.step.hidden_steps, 3);
  EXPECT_NEAR(a.step.shift_residual_mm, 12.3, 1e-9);
  EXPECT_EQ(a.raw_wrist, t.raw_wrist);
  EXPECT_EQ(a.wrist, t.wrist);
  EXPECT_EQ(r.hand_trace[1].track_id, 3);
  EXPECT_TRUE(r.hand_trace[1].step.probe);
  EXPECT_FALSE(r.hand_trace[1].step.shift_found);

  const std::string text = test::readText(dir.file("hand_trace.csv"));
  const std::string header = text.substr(0, text.find('\n') + 1);
  const std::string good = "4,1,0,0,0,0,0,0,1,0,0,0,5,0,0,0,0,0,0,0,-1,0,0,0,0,0,0,0,0,0\n";
  test::writeText(dir.file("hand_trace.csv"),
                  header + good + "5,1,0,0,0,0,0,0,2,0,0,0,5,0,0,0,0,0,0,0,-1,0,0,0,0,0,0,0,0,0\n");
  EXPECT_ERROR_WITH(readRunResults(dir.path()), "hand_trace.csv:3:", "shift_found '2' is not 0 or 1");
  test::writeText(dir.file("hand_trace.csv"),
                  header + good + "5,1,0,0,0,0,0,0,1,0,0,0,-5,0,0,0,0,0,0,0,-1,0,0,0,0,0,0,0,0,0\n");
  EXPECT_ERROR_WITH(readRunResults(dir.path()), "hand_trace.csv:3:", "near_start '-5' is not a count");
  test::writeText(dir.file("hand_trace.csv"), header + good + good);
  EXPECT_ERROR_WITH(readRunResults(dir.path()), "hand_trace.csv:3:", "frame 4 has a second row");
  test::writeText(dir.file("hand_trace.csv"), header + "5,1,0,0,x\n");
  EXPECT_ERROR_WITH(readRunResults(dir.path()), "hand_trace.csv:2:", "expected 30 fields");
}

TEST(RunResults, MissingStageOneTwoFilesAreErrors) {
  TempDir dir;
  EXPECT_ERROR_WITH(readRunResults(dir.path()), "tracks.csv", "cannot be opened");
  test::writeText(dir.file("tracks.csv"), kTracks);
  EXPECT_ERROR_WITH(readRunResults(dir.path()), "hand.csv", "cannot be opened");
  test::writeText(dir.file("hand.csv"), kHand);
  test::writeText(dir.file("segments.csv"), kSegments);
  EXPECT_ERROR_WITH(readRunResults(dir.path()), "segments.csv", "without recognition.csv");
}

TEST(RunResults, ARecordRoundedAsWrittenIsWhatTheFileReadsBackToTheBit) {
  TempDir dir;
  std::vector<TrackRecord> tracks;
  std::vector<HandRecord> hand;
  for (int i = 0; i < 200; ++i) {
    const double x = -987.654321 + 13.37 * i, y = 0.049999 * i - 4.95, z = 2500.0 + 1.0 / (i + 3);
    TrackRecord t;
    t.frame = i;
    t.track_id = 1 + i % 3;
    t.ellipsoid.center = Eigen::Vector3d(x, y, z);
    t.ellipsoid.axes = Eigen::Vector3d(60.04 + 0.01 * i, 40.05, 49.95);
    t.ellipsoid.theta = -1.23456789 + 0.0123 * i;
    tracks.push_back(t);
    hand.push_back({i, t.track_id, Eigen::Vector3d(y, z, x), i % 7 == 0});
  }
  writeTracksCsv(dir.file("tracks.csv"), tracks);
  writeHandCsv(dir.file("hand.csv"), hand);
  const RunResults r = readRunResults(dir.path());
  ASSERT_EQ(r.tracks.size(), tracks.size());
  ASSERT_EQ(r.hand.size(), hand.size());
  for (size_t i = 0; i < tracks.size(); ++i) {
    const TrackRecord t = roundedAsWritten(tracks[i]);
    EXPECT_EQ(t.ellipsoid.center, r.tracks[i].ellipsoid.center) << i;  // exactly, not nearly
    EXPECT_EQ(t.ellipsoid.axes, r.tracks[i].ellipsoid.axes) << i;
    EXPECT_EQ(t.ellipsoid.theta, r.tracks[i].ellipsoid.theta) << i;
    EXPECT_NE(t.ellipsoid.center, tracks[i].ellipsoid.center) << i;  // it was rounded
    EXPECT_EQ(roundedAsWritten(hand[i]).wrist, r.hand[i].wrist) << i;
    EXPECT_EQ(roundedAsWritten(t).ellipsoid.center, t.ellipsoid.center) << i;  // once is enough
  }
  EXPECT_EQ(roundedAsWritten(tracks[0]).ellipsoid.center.x(), -987.7);
}

TEST(RunResults, HowManyFramesTheRunProcessedComesFromItsOptions) {
  TempDir dir;
  writeStages12(dir);
  EXPECT_EQ(readRunResults(dir.path()).frames, -1);  // not recorded
  test::writeText(dir.file("options.yaml"), "%YAML:1.0\n---\nsequence: \"s\"\nframes: 4\nseconds: 0.5\n");
  EXPECT_EQ(readRunResults(dir.path()).frames, 4);
  // Its last frame, of a sequence with frames 0, 1, 3, 4, 7 (dropped frames in between).
  const std::vector<int> frames = {0, 1, 3, 4, 7};
  EXPECT_EQ(lastRunFrame(4, frames), 4);
  EXPECT_EQ(lastRunFrame(5, frames), 7);
  EXPECT_EQ(lastRunFrame(9, frames), 7);
  EXPECT_EQ(lastRunFrame(-1, frames), 7);  // not recorded: all
  EXPECT_EQ(lastRunFrame(0, frames), -1);
  test::writeText(dir.file("options.yaml"), "%YAML:1.0\n---\nframes: many\n");
  EXPECT_ERROR_WITH(readRunResults(dir.path()), "options.yaml", "frames");
  test::writeText(dir.file("options.yaml"), "%YAML:1.0\n---\nframes: -2\n");
  EXPECT_ERROR_WITH(readRunResults(dir.path()), "options.yaml", "frames");
}

}  // namespace
}  // namespace triact
