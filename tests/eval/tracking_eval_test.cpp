// scoreTracking on a hand-made run: the Fig. 5 figures, the frames far off and their longest
// run, and the error per labelled action.

#include "core/eval/tracking_eval.h"

#include <gtest/gtest.h>

#include <cmath>

namespace triact {
namespace {

TEST(TrackingScore, CountsTheFramesFarOffTheirLongestRunAndTheErrorPerAction) {
  // Ten frames, the wrist at the origin; the estimate `error` mm off along x, none in frame 8.
  const double errors[] = {10, 150, 150, 20, 120, 130, 140, 150, NAN, 200};
  GroundTruth gt;
  std::vector<HandEstimate> hand;
  for (int f = 0; f < 10; ++f) {
    gt[f].wrist = Eigen::Vector3d::Zero();
    if (std::isnan(errors[f])) continue;
    HandEstimate h;
    h.frame = f;
    h.track_id = 1;
    h.wrist = Eigen::Vector3d(errors[f], 0, 0);
    hand.push_back(h);
  }
  const std::vector<Segment> labels = {{0, 4, "screw1"}, {5, 7, "transfer"}, {8, 8, "plug"}, {9, 9, "transfer"}};
  const TrackingScore s = scoreTracking("seq", hand, gt, labels);
  EXPECT_EQ(s.frames, 10);
  EXPECT_EQ(s.estimated, 9);
  EXPECT_NEAR(s.mean_error_mm, 1070.0 / 9.0, 1e-9);
  // Over 100 mm: frames 1-2, 4-7 and 9. Frame 8 has no estimate and ends the run 4-7.
  EXPECT_EQ(s.far_frames, 7);
  EXPECT_EQ(s.longest_far_begin, 4);
  EXPECT_EQ(s.longest_far_end, 7);
  EXPECT_EQ(s.longestFarFrames(), 4);
  // Per action, in the order the labels first name them; plug's one frame has no estimate.
  ASSERT_EQ(s.by_action.size(), 3u);
  EXPECT_EQ(s.by_action[0].action, "screw1");
  EXPECT_EQ(s.by_action[0].frames, 5);
  EXPECT_NEAR(s.by_action[0].mean_error_mm, 90.0, 1e-9);
  EXPECT_EQ(s.by_action[1].action, "transfer");
  EXPECT_EQ(s.by_action[1].frames, 4);
  EXPECT_NEAR(s.by_action[1].mean_error_mm, 155.0, 1e-9);
  EXPECT_EQ(s.by_action[2].action, "plug");
  EXPECT_EQ(s.by_action[2].frames, 0);

  const std::string text = formatTrackingScores({s});
  EXPECT_NE(text.find("70.0%  4 frames (4-7)"), std::string::npos) << text;
  EXPECT_NE(text.find("     screw1  transfer      plug"), std::string::npos) << text;
  EXPECT_NE(text.find("      90.0     155.0         -"), std::string::npos) << text;
  const nlohmann::json j = s.toJson();
  EXPECT_EQ(j["far_frames"], 7);
  EXPECT_EQ(j["longest_far"]["begin_frame"], 4);
  EXPECT_EQ(j["longest_far"]["frames"], 4);
  EXPECT_TRUE(j["by_action"][2]["mean_error_mm"].is_null());

  // Without labels there is no per-action table; without a far frame no longest run.
  for (auto& h : hand) h.wrist = Eigen::Vector3d(5, 0, 0);
  const TrackingScore close = scoreTracking("seq", hand, gt);
  EXPECT_EQ(close.far_frames, 0);
  EXPECT_EQ(close.longestFarFrames(), 0);
  EXPECT_TRUE(close.toJson()["longest_far"].is_null());
  EXPECT_EQ(formatTrackingScores({close}).find("labelled action"), std::string::npos);
}

TEST(TrackingScore, SplitsTheErrorWhereCam0DidNotSeeTheTrueHand) {
  Camera cam0;  // 640 x 480, looking along +z from the origin
  cam0.K << 500, 0, 320, 0, 500, 240, 0, 0, 1;
  GroundTruth gt;
  for (int f = 0; f < 4; ++f) {
    HandGroundTruth g;
    g.wrist = Eigen::Vector3d(0, 0, 2000);
    g.fingertip = Eigen::Vector3d(0, 180, 2000);
    gt[f] = g;
  }
  // Frame 0: no surface seen; 1: a wall 1000 mm in front of the hand; 2: the hand itself; 3: no depth map.
  auto depth = [](int frame) {
    if (frame == 3) return cv::Mat();
    const uint16_t z = frame == 0 ? 0 : frame == 1 ? 1000 : 1995;
    return cv::Mat(480, 640, CV_16U, cv::Scalar(z));
  };
  const auto hidden = handHiddenInCam0(gt, cam0, depth);
  ASSERT_EQ(hidden.size(), 3u);
  EXPECT_FALSE(hidden.at(0));
  EXPECT_TRUE(hidden.at(1));
  EXPECT_FALSE(hidden.at(2));
  std::vector<HandEstimate> hand;
  for (int f = 0; f < 4; ++f) hand.push_back({f, 1, gt[f].wrist + Eigen::Vector3d(10.0 * (f + 1), 0, 0), false});
  const TrackingScore s = scoreTracking("seq", hand, gt, {}, hidden);
  EXPECT_EQ(s.hidden_frames, 1);
  EXPECT_EQ(s.visible_frames, 2);
  EXPECT_NEAR(s.hidden_error_mm, 20.0, 1e-9);
  EXPECT_NEAR(s.visible_error_mm, 20.0, 1e-9);  // (10 + 30) / 2
  EXPECT_EQ(s.toJson()["cam0_visibility"]["hidden_frames"], 1);
  EXPECT_NE(formatTrackingScores({s}).find("hidden from cam0"), std::string::npos);
  // Without depth maps there is no verdict, and the table says so.
  const TrackingScore none = scoreTracking("seq", hand, gt);
  EXPECT_EQ(none.hidden_frames, -1);
  EXPECT_TRUE(none.toJson()["cam0_visibility"].is_null());
  EXPECT_EQ(formatTrackingScores({none}).find("hidden from cam0"), std::string::npos);
}

TEST(TrackingScore, SaysWhereAlongTheArmTheEstimatesLie) {
  // The wrist at the origin, the forearm point up +y, the fingertip along +x (a bent hand).
  GroundTruth gt;
  for (int f = 0; f < 3; ++f) {
    HandGroundTruth g;
    g.wrist = Eigen::Vector3d::Zero();
    g.forearm = Eigen::Vector3d(0, 170, 0);
    g.fingertip = Eigen::Vector3d(180, 0, 0);
    gt[f] = g;
  }
  gt[3].wrist = Eigen::Vector3d::Zero();  // no forearm point or fingertip: not counted
  // Up the forearm by 60, 90 and 30 mm, and towards the fingertip by 30, 0 and -30 mm.
  const Eigen::Vector3d offsets[] = {{30, 60, 0}, {0, 90, 5}, {-30, 30, -5}, {500, 500, 500}};
  std::vector<HandEstimate> hand;
  for (int f = 0; f < 4; ++f) hand.push_back({f, 1, offsets[f], false});
  const TrackingScore s = scoreTracking("seq", hand, gt);
  EXPECT_EQ(s.arm_frames, 3);
  EXPECT_NEAR(s.up_forearm_mm, 60.0, 1e-9);
  EXPECT_NEAR(s.to_fingertip_mm, 0.0, 1e-9);
  EXPECT_EQ(s.toJson()["error_along_arm"]["frames"], 3);
  EXPECT_NEAR(s.toJson()["error_along_arm"]["up_forearm_mm"].get<double>(), 60.0, 1e-9);
  const std::string text = formatTrackingScores({s});
  EXPECT_NE(text.find("up the forearm"), std::string::npos);
  EXPECT_NE(text.find("60.0"), std::string::npos);
  // Without the forearm point there is no such figure, and no such table.
  GroundTruth wrist_only;
  for (int f = 0; f < 4; ++f) wrist_only[f].wrist = Eigen::Vector3d::Zero();
  const TrackingScore none = scoreTracking("seq", hand, wrist_only);
  EXPECT_EQ(none.arm_frames, 0);
  EXPECT_TRUE(none.toJson()["error_along_arm"].is_null());
  EXPECT_EQ(formatTrackingScores({none}).find("up the forearm"), std::string::npos);
}

// Several sequences: a line over all of them (the Fig. 5 figures a user compares runs by),
// leaving out a sequence without ground truth; none for one sequence.
TEST(TrackingScore, ALineSumsUpSeveralSequences) {
  const auto score = [](const std::string& name, int frames, int estimated, double mean, double std, int reinit) {
    TrackingScore s;
    s.name = name;
    s.frames = frames;
    s.estimated = estimated;
    s.mean_error_mm = mean;
    s.std_error_mm = std;
    s.reinitialisations = reinit;
    return s;
  };
  const std::vector<TrackingScore> scores = {score("a", 100, 100, 20.0, 15.0, 1), score("b", 300, 200, 40.0, 5.0, 2),
                                             score("no_truth", 0, 0, 0.0, 0.0, 0)};
  const TrackingSummary sum = summarizeTracking(scores);
  EXPECT_EQ(sum.sequences, 2);
  EXPECT_DOUBLE_EQ(sum.mean_of_means_mm, 30.0);
  EXPECT_EQ(sum.reinitialisations, 3);
  const std::string text = formatTrackingScores(scores);
  EXPECT_NE(text.find("over the 2: mean error 30.0 mm (the sequences' means 20.0-40.0), std 5.0-15.0 mm, 3 "
                      "re-initialisations, a hand estimate in 75.0% of the frames\n"),
            std::string::npos)
      << text;
  const nlohmann::json j = sum.toJson();
  EXPECT_EQ(j["std_error_mm_range"][0], 5.0);
  EXPECT_EQ(j["std_error_mm_range"][1], 15.0);
  EXPECT_EQ(j["estimated"], 300);
  EXPECT_EQ(formatTrackingScores({scores[0]}).find("over the"), std::string::npos);
}

}  // namespace
}  // namespace triact
