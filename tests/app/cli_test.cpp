#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <regex>
#include <sstream>

#include "app/cli/commands.h"
#include "app/cli/progress_printer.h"
#include "core/eval/tracking_eval.h"
#include "core/io/csv.h"
#include "core/io/pfm.h"
#include "core/io/ply.h"
#include "core/io/run_results.h"
#include "core/io/sequence.h"
#include "core/tracking/wrist_model.h"
#include "tests/support/temp_dir.h"

namespace fs = std::filesystem;

namespace triact::cli {
namespace {

struct Result {
  int status;
  std::string out, err;
};

Result run(std::vector<std::string> args) {
  args.insert(args.begin(), "triact");
  std::ostringstream out, err;
  const int status = runCommandLine(args, out, err);
  return {status, out.str(), err.str()};
}

int lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

// The time left is that of the current phase: when a command goes on to its next sequence
// (the count starting again), it is not estimated from the time the earlier ones took.
TEST(ProgressPrinter, EstimatesTheTimeLeftOfEachPhaseFromItsOwnStart) {
  using Clock = ProgressPrinter::Clock;
  double now_s = 0.0;
  const auto clock = [&] { return Clock::time_point{} + std::chrono::milliseconds(std::lround(now_s * 1000)); };
  std::ostringstream err;
  ProgressPrinter printer(err, true, clock);
  const auto line = [&](ProgressPrinter& p, size_t done, size_t total, const std::string& what, double at_s) {
    now_s = at_s;
    err.str("");
    p.update(done, total, what);
    return err.str();
  };
  EXPECT_NE(line(printer, 0, 100, "tracking a", 0.0).find("0/100 (  0%)   "), std::string::npos);  // no estimate
  EXPECT_NE(line(printer, 25, 100, "tracking a", 10.0).find("25/100 ( 25%), 30 s left"), std::string::npos);
  EXPECT_NE(line(printer, 100, 100, "tracking a", 40.0).find("0 s left"), std::string::npos);
  // The next sequence began at 40 s: 10 of 50 frames in 5 s, 20 s left (not 40 * 40 / 10).
  EXPECT_NE(line(printer, 10, 50, "tracking b", 45.0).find("10/50 ( 20%), 20 s left"), std::string::npos);
  EXPECT_NE(line(printer, 20, 50, "tracking b", 50.0).find("20/50 ( 40%), 15 s left"), std::string::npos);
  // The same phase begun again (the count goes back): from the last update, at 50 s.
  EXPECT_NE(line(printer, 5, 50, "tracking b", 60.0).find("5/50 ( 10%), 90 s left"), std::string::npos);
  // Lines closer than 0.1 s are not printed.
  EXPECT_EQ(line(printer, 6, 50, "tracking b", 60.05), "");

  // A count that goes on over several phases (synth-set): from where the last phase ended.
  now_s = 0.0;
  ProgressPrinter cumulative(err, true, clock);
  EXPECT_NE(line(cumulative, 10, 100, "rendering x", 10.0).find("10/100 ( 10%), 90 s left"), std::string::npos);
  EXPECT_NE(line(cumulative, 40, 100, "rendering y", 20.0).find("40/100 ( 40%), 20 s left"), std::string::npos);
}

// A small generated sequence, shared by the tests of this file (copied before breaking it).
const std::string& generated() {
  static test::TempDir dir;
  static const std::string path = [] {
    const std::string p = dir.file("seq");
    const Result r = run({"synth", p, "--frames", "6", "--width", "160", "--height", "120", "--focal", "200"});
    EXPECT_EQ(r.status, 0) << r.err;
    return p;
  }();
  return path;
}

// Copies the generated sequence, applies `breakIt` and runs `triact info` on the copy.
Result infoOnBroken(const std::function<void(const std::string&)>& breakIt) {
  static test::TempDir dir;
  static int n = 0;
  const std::string copy = dir.file("broken" + std::to_string(n++));
  fs::copy(generated(), copy, fs::copy_options::recursive);
  breakIt(copy);
  return run({"info", copy});
}

void replaceInFile(const std::string& path, const std::string& pattern, const std::string& replacement) {
  test::writeText(path, std::regex_replace(test::readText(path), std::regex(pattern), replacement,
                                           std::regex_constants::format_first_only));
}

TEST(Cli, HelpAndUsage) {
  const Result help = run({"--help"});
  EXPECT_EQ(help.status, 0);
  for (const char* cmd : {"info", "synth", "synth-set"}) EXPECT_NE(help.out.find(cmd), std::string::npos) << cmd;
  const Result synth_help = run({"synth", "--help"});
  EXPECT_EQ(synth_help.status, 0);
  EXPECT_NE(synth_help.out.find("--viewpoint"), std::string::npos);

  for (const auto& args : std::vector<std::vector<std::string>>{{}, {"frobnicate"}, {"info"}, {"synth", "x", "--frames", "many"}}) {
    const Result r = run(args);
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(lines(r.err), 1) << r.err;
  }
}

TEST(Cli, InfoAcceptsAGeneratedSequence) {
  const Result r = run({"info", generated()});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("frames:     6 (0-5, 0 dropped)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("cam0-cam1 150.0 mm"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("24 checked, all valid"), std::string::npos) << r.out;
  EXPECT_TRUE(r.err.empty()) << r.err;
}

TEST(Cli, RunAcceptsEveryRigTheGeneratorMakes) {
  // Each of the generator's rig options, as `triact info` accepts it, runs through all three
  // stages (the built-in models) and says where the partners lie.
  test::TempDir dir;
  const std::vector<std::pair<std::vector<std::string>, std::string>> rigs = {
      {{"--partner-side", "left"}, "(left of cam0), cam0-cam2 150.0 mm (below cam0)"},
      {{"--vertical-partner", "above"}, "(right of cam0), cam0-cam2 150.0 mm (above cam0)"},
      {{"--roll", "180"}, "turned 180.0 deg from upright"},
      {{"--roll", "90", "--partner-side", "left", "--vertical-partner", "above"}, "turned 90.0 deg"},
      {{"--roll", "-35", "--no-up"}, "estimated from the scene"},
      {{"--fps", "10"}, "0.40 s, times from frames.csv"},
      {{"--fps", "30", "--width", "752", "--height", "480"}, "752x480"},
      {{"--width", "1280", "--height", "960"}, "1280x960, f = 1"},
  };
  int n = 0;
  for (const auto& [flags, expected] : rigs) {
    const std::string seq = dir.file("rig" + std::to_string(n++));
    std::vector<std::string> synth = {"synth", seq, "--frames", "5", "--distractors", "0"};
    synth.insert(synth.end(), flags.begin(), flags.end());
    ASSERT_EQ(run(synth).status, 0) << flags.front();
    const Result info = run({"info", seq});
    ASSERT_EQ(info.status, 0) << info.err;
    EXPECT_NE(info.out.find(expected), std::string::npos) << info.out;
    const Result r = run({"run", seq});
    EXPECT_EQ(r.status, 0) << flags.front() << ": " << r.err;
    EXPECT_TRUE(fs::exists(seq + "/triact/segments.csv")) << flags.front();
    const std::string options = test::readText(seq + "/triact/options.yaml");
    EXPECT_NE(options.find(flags.back() == "--no-up" ? "up_source: \"estimated\"" : "up_source: \"rig.yaml\""),
              std::string::npos)
        << options;
  }
}

TEST(Cli, SynthRejectsBadOptions) {
  test::TempDir dir;
  const Result r = run({"synth", dir.file("x"), "--frames", "0"});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--frames"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir.file("x")));
  // More interruptions than fit: said before anything is written.
  const Result too_many = run({"synth", dir.file("y"), "--frames", "200", "--interruptions", "1"});
  EXPECT_EQ(too_many.status, 1);
  EXPECT_NE(too_many.err.find("--interruptions"), std::string::npos) << too_many.err;
  EXPECT_NE(too_many.err.find("--frames 266 or more"), std::string::npos) << too_many.err;
  EXPECT_FALSE(fs::exists(dir.file("y")));
}

TEST(Cli, InfoRejectsEachBrokenVariantWithTheRightMessage) {
  struct Case {
    const char* what;
    std::function<void(const std::string&)> breakIt;
    std::vector<std::string> expected;
  };
  const std::vector<Case> cases = {
      {"missing rig key", [](const std::string& d) { replaceInFile(d + "/rig.yaml", "image_height", "height"); },
       {"rig.yaml", "cam0.image_height", "missing"}},
      {"non-orthonormal R",
       [](const std::string& d) { replaceInFile(d + "/rig.yaml", "data: \\[ 1\\., 0\\., 0\\.", "data: [ 1.1, 0., 0."); },
       {"rig.yaml", "cam0.R", "not orthonormal"}},
      {"mismatched frames", [](const std::string& d) { fs::remove(d + "/cam2/000003.png"); },
       {"cam2", "lacks frame 000003"}},
      {"corrupt png", [](const std::string& d) { test::writeText(d + "/cam1/000002.png", "not a png"); },
       {"cam1/000002.png", "corrupt"}},
      {"malformed csv row",
       [](const std::string& d) { test::writeText(d + "/frames.csv", "frame,time_ms\n0,0\n1,71,3\n"); },
       {"frames.csv:3:", "expected 2 fields"}},
      {"overlapping labels",
       [](const std::string& d) {
         test::writeText(d + "/labels.csv", "begin_frame,end_frame,action\n0,3,transfer\n3,5,screw1\n");
       },
       {"labels.csv:3:", "overlaps"}},
      {"unknown action",
       [](const std::string& d) { test::writeText(d + "/labels.csv", "begin_frame,end_frame,action\n0,5,hammer\n"); },
       {"labels.csv:2:", "unknown action 'hammer'"}},
      {"wrong image size",
       [](const std::string& d) { fs::copy_file(generated() + "/depth/cam0/000001.png", d + "/cam0/000001.png",
                                                fs::copy_options::overwrite_existing); },
       {"cam0/000001.png", "8-bit"}},
  };
  for (const auto& c : cases) {
    const Result r = infoOnBroken(c.breakIt);
    EXPECT_EQ(r.status, 1) << c.what;
    EXPECT_EQ(lines(r.err), 1) << c.what << ": " << r.err;
    for (const auto& part : c.expected) EXPECT_NE(r.err.find(part), std::string::npos) << c.what << ": " << r.err;
  }
}

TEST(Cli, BenchTimesEveryStage) {
  const Result r = run({"bench", "--frames", "4"});
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* row : {"render a frame triple", "stereo, both pairs", "optical flow", "stage 1 per frame",
                          "stage 2 per tracked ellipsoid", "stages 1-2"})
    EXPECT_NE(r.out.find(row), std::string::npos) << row << " missing from:\n" << r.out;
  // Stage 2 tracks the working hand too, seeded at the true wrist: an estimate in every frame.
  const auto hand = r.out.find("the working hand estimated (stage 2)");
  ASSERT_NE(hand, std::string::npos) << r.out;
  EXPECT_NE(r.out.find("4 of 4 frames", hand), std::string::npos) << r.out;
  EXPECT_EQ(run({"bench", "--frames", "1"}).status, 1);
}

// bench takes run's stage 1-2 flags: with every moving point clustered (the halo points too)
// there are more objects, so more tracks; a value out of the flag's range is a usage error.
TEST(Cli, BenchRunsWithRunsStageOneAndTwoOptions) {
  auto tracksPerFrame = [](const Result& r) {
    const auto end = r.out.find(" tracks per frame)");
    const auto at = end == std::string::npos ? end : r.out.rfind('(', end);
    return at == std::string::npos ? -1.0 : std::stod(r.out.substr(at + 1));
  };
  const Result filtered = run({"bench", "--frames", "8"});
  const Result all = run({"bench", "--frames", "8", "--cluster-min-change", "0"});
  ASSERT_EQ(filtered.status, 0) << filtered.err;
  ASSERT_EQ(all.status, 0) << all.err;
  EXPECT_GT(tracksPerFrame(all), tracksPerFrame(filtered) + 1.0) << all.out << "\n" << filtered.out;
  EXPECT_GT(tracksPerFrame(filtered), 0.0) << filtered.out;
  const Result bad = run({"bench", "--frames", "4", "--cluster-min-change", "-1"});
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("cluster-min-change"), std::string::npos) << bad.err;
  EXPECT_EQ(run({"bench", "--frames", "4", "--flow-finest-scale", "1"}).status, 0);
  const Result bad_scale = run({"bench", "--frames", "4", "--flow-finest-scale", "9"});
  EXPECT_EQ(bad_scale.status, 1);
  EXPECT_NE(bad_scale.err.find("flow-finest-scale"), std::string::npos) << bad_scale.err;
}

TEST(Cli, StereoPairWritesAMiddleburyPfm) {
  test::TempDir dir;
  // A textured image and its copy shifted by 7 px: every matched pixel has disparity 7.
  cv::Mat left(60, 120, CV_8UC1), right;
  cv::RNG rng(5);
  rng.fill(left, cv::RNG::UNIFORM, 0, 256);
  cv::GaussianBlur(left, left, cv::Size(0, 0), 1.0);
  const cv::Mat M = (cv::Mat_<double>(2, 3) << 1, 0, 7, 0, 1, 0);
  cv::warpAffine(left, right, M, left.size(), cv::INTER_NEAREST | cv::WARP_INVERSE_MAP, cv::BORDER_REFLECT);
  cv::imwrite(dir.file("l.png"), left);
  cv::imwrite(dir.file("r.png"), right);
  const Result r = run({"stereo-pair", dir.file("l.png"), dir.file("r.png"), "--out", dir.file("d.pfm"),
                        "--max-disparity", "16"});
  ASSERT_EQ(r.status, 0) << r.err;
  const cv::Mat d = readPfm(dir.file("d.pfm"));
  ASSERT_EQ(d.size(), left.size());
  int matched = 0, unmatched = 0;
  for (int y = 0; y < d.rows; ++y)
    for (int x = 0; x < d.cols; ++x) {
      const float v = d.at<float>(y, x);
      if (std::isinf(v)) {
        ++unmatched;  // no match is written as inf
        continue;
      }
      ++matched;
      EXPECT_NEAR(v, 7.0f, 0.5f) << x << "," << y;
    }
  EXPECT_GT(matched, 0.6 * d.total());
  EXPECT_GT(unmatched, 0);  // at least the left border, where no match exists
  const Result bad = run({"stereo-pair", dir.file("l.png"), dir.file("missing.png"), "--out", dir.file("x.pfm")});
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("missing.png"), std::string::npos) << bad.err;
}

TEST(Cli, SceneFlowWritesAPlyOfOneFrameAndScoresASequence) {
  test::TempDir dir;
  // A short sequence at full size: the stereo needs the real focal length and baselines.
  const std::string seq = dir.file("seq");
  ASSERT_EQ(run({"synth", seq, "--frames", "4", "--seed", "3"}).status, 0);
  const Result one = run({"sceneflow", seq, "--frame", "2", "--ply", dir.file("f.ply")});
  ASSERT_EQ(one.status, 0) << one.err;
  EXPECT_NE(one.out.find("frame 2: "), std::string::npos) << one.out;
  const PlyCloud cloud = readPly(dir.file("f.ply"));
  EXPECT_GT(cloud.positions.size(), 10000u);
  EXPECT_EQ(cloud.velocities.size(), cloud.positions.size());
  for (size_t i = 0; i < cloud.positions.size(); i += 97) {
    EXPECT_GT(cloud.positions[i].z(), 1000.0f);  // in front of the rig
    EXPECT_EQ(cloud.velocities[i].z(), 0.0f);    // lateral velocities only (cam0 = world here)
  }
  const Result all = run({"sceneflow", seq, "--json", dir.file("sf.json")});
  ASSERT_EQ(all.status, 0) << all.err;
  EXPECT_NE(all.out.find("seq"), std::string::npos);
  const std::string json = test::readText(dir.file("sf.json"));
  EXPECT_NE(json.find("\"disparity_error_median_px\""), std::string::npos);
  EXPECT_EQ(run({"sceneflow", seq, "--frame", "99"}).status, 1);
  EXPECT_EQ(run({"sceneflow", seq, "--ply", dir.file("x.ply")}).status, 1);  // --ply needs --frame
}

TEST(Cli, RunWritesTracksAndHandAndEvalScoresThem) {
  test::TempDir dir;
  const std::string seq = dir.file("seq");
  ASSERT_EQ(run({"synth", seq, "--frames", "40", "--seed", "21"}).status, 0);
  const Result r = run({"run", seq});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("40 frames"), std::string::npos) << r.out;
  const std::string tracks = test::readText(seq + "/triact/tracks.csv");
  EXPECT_EQ(tracks.substr(0, tracks.find('\n')), "frame,track_id,cx,cy,cz,theta,a,b,c");
  const auto hand = readHandCsv(seq + "/triact/hand.csv");
  EXPECT_GE(hand.size(), 36u);  // a hand estimate in (almost) every frame
  const std::string options = test::readText(seq + "/triact/options.yaml");
  EXPECT_NE(options.find("dis_finest_scale: -1"), std::string::npos) << options;
  EXPECT_NE(options.find("hand_fine_flow: 0"), std::string::npos) << options;
  EXPECT_NE(options.find("hand_velocity_sigma_mm_s: 0"), std::string::npos) << options;
  EXPECT_NE(options.find("hand_start_radius_mm: 90"), std::string::npos) << options;
  EXPECT_NE(options.find("hand_start_settled_mm: 50"), std::string::npos) << options;
  EXPECT_NE(options.find("hand_probe_mm: 120"), std::string::npos) << options;
  EXPECT_NE(options.find("regular_after_other_track: 8"), std::string::npos) << options;
  EXPECT_NE(options.find("regular_after_lost_track: 4"), std::string::npos) << options;
  EXPECT_NE(options.find("unknown_hand_mm: 250"), std::string::npos) << options;
  EXPECT_NE(options.find("min_interruption_s: 1"), std::string::npos) << options;
  EXPECT_NE(options.find("handover_frames: 4"), std::string::npos) << options;
  EXPECT_NE(options.find("hand_handover_steps: 8"), std::string::npos) << options;
  EXPECT_NE(options.find("handover_min_distance_mm: 200"), std::string::npos) << options;
  const auto sequence = Sequence::open(seq);
  const TrackingScore score = scoreTracking("seq", hand, sequence->groundTruth());
  // The tracker makes 38 mm of it (max 60 mm); issue 4's goal is 45 mm on the benchmark set.
  EXPECT_LT(score.mean_error_mm, 60.0);
  EXPECT_LT(score.max_error_mm, 120.0);
  // The built-in wrist model corrects it (this sequence is none of those it learned from): 38
  // -> 20 mm.
  EXPECT_NE(options.find("wrist_model: \"" + std::string(TRIACT_SOURCE_DIR) + "/resources/hand/wrist_model.yaml.gz\""),
            std::string::npos)
      << options;
  ASSERT_EQ(
      run({"run", seq, "--model", "none", "--wrist-model", "none", "--out", dir.file("raw"), "--hand-trace"}).status,
      0);
  const auto raw_hand = readHandCsv(dir.file("raw/hand.csv"));
  const double raw = scoreTracking("seq", raw_hand, sequence->groundTruth()).mean_error_mm;
  EXPECT_LT(score.mean_error_mm, raw - 10.0) << raw << " -> " << score.mean_error_mm;
  // --hand-trace: a row per step of the hand, from the second frame (in the first its track was
  // chosen); each step starts where the one before left the palm, and the palm and axis give
  // the wrist (75 mm up the axis), here uncorrected: hand.csv's. Without it, no trace (an
  // earlier run's is removed).
  const std::vector<std::string> header = {
      "frame",       "track_id",    "start_x",     "start_y", "start_z",    "flow_x", "flow_y",       "flow_z",
      "shift_found", "shift_x",     "shift_y",     "shift_z", "near_start", "probe",  "held_still",   "speed_limited",
      "palm_x",      "palm_y",      "palm_z",      "axis_x",  "axis_y",     "axis_z", "hidden_steps", "shift_residual",
      "raw_wrist_x", "raw_wrist_y", "raw_wrist_z", "wrist_x", "wrist_y",    "wrist_z"};
  std::vector<std::vector<double>> trace;
  readCsv(dir.file("raw/hand_trace.csv"), header, [&](int, const std::vector<std::string>& fields) {
    trace.emplace_back();
    for (const auto& v : fields) trace.back().push_back(std::stod(v));
  });
  ASSERT_EQ(trace.size() + 1, raw_hand.size());
  int found = 0;
  for (size_t i = 0; i < trace.size(); ++i) {
    const auto& t = trace[i];
    const HandEstimate& h = raw_hand[i + 1];
    EXPECT_EQ(t[0], h.frame);
    EXPECT_EQ(t[1], h.track_id);
    const Eigen::Vector3d palm(t[16], t[17], t[18]), axis(t[19], t[20], t[21]), wrist(t[27], t[28], t[29]);
    EXPECT_LT((palm + 75.0 * axis - wrist).norm(), 0.2) << "frame " << h.frame;
    EXPECT_LT((wrist - h.wrist).norm(), 0.1) << "frame " << h.frame;
    if (i > 0) {
      const Eigen::Vector3d start(t[2], t[3], t[4]), before(trace[i - 1][16], trace[i - 1][17], trace[i - 1][18]);
      EXPECT_LT((start - before).norm(), 0.1) << "frame " << h.frame;
    }
    found += t[8] == 1.0;
  }
  EXPECT_GT(found, static_cast<int>(trace.size()) / 2) << "the hand's mean shift found it in most frames";
  // eval --events lists the run's events, the palm behind its mean shift among them: made so
  // in 3 steps of the trace (100 mm off), with the steps before and after on it.
  {
    RunResults traced = readRunResults(dir.file("raw"));
    ASSERT_GT(traced.hand_trace.size(), 14u);
    for (size_t k = 9; k <= 13; ++k) {
      HandStep& t = traced.hand_trace[k].step;
      t.shift_found = true;
      t.shift = t.palm + Eigen::Vector3d(0, k >= 10 && k <= 12 ? 100.0 : 0.0, 0);
    }
    writeHandTraceCsv(dir.file("raw/hand_trace.csv"), traced.hand_trace);
    const Result ev = run({"eval", seq, "--results", dir.file("raw"), "--events", "--json", dir.file("events.json")});
    ASSERT_EQ(ev.status, 0) << ev.err;
    const std::string behind = "frame " + std::to_string(traced.hand_trace[10].frame) +
                               "  palm behind: palm behind its mean shift for 3 steps (up to 100 mm";
    EXPECT_NE(ev.out.find("Events of seq ("), std::string::npos) << ev.out;
    EXPECT_NE(ev.out.find(behind), std::string::npos) << ev.out;
    const auto listed = nlohmann::json::parse(test::readText(dir.file("events.json")))["events"]["seq"];
    ASSERT_TRUE(listed.is_array());
    EXPECT_TRUE(std::any_of(listed.begin(), listed.end(), [&](const nlohmann::json& e) {
      return e["kind"] == "palm behind" && e["frame"] == traced.hand_trace[10].frame;
    })) << listed.dump();
    EXPECT_EQ(run({"eval", seq, "--results", dir.file("raw")}).out.find("Events of"), std::string::npos);
  }
  ASSERT_EQ(run({"run", seq, "--model", "none", "--out", dir.file("raw"), "--max-frames", "5"}).status, 0);
  EXPECT_FALSE(fs::exists(dir.file("raw/hand_trace.csv")));
  const Result e = run({"eval", seq, "--json", dir.file("eval.json")});
  ASSERT_EQ(e.status, 0) << e.err;
  EXPECT_NE(e.out.find("Fig. 5"), std::string::npos);
  EXPECT_NE(test::readText(dir.file("eval.json")).find("\"mean_error_mm\""), std::string::npos);
  // A run of part of the sequence is scored over the frames it processed, and eval says so.
  ASSERT_EQ(run({"run", seq, "--model", "none", "--max-frames", "10"}).status, 0);
  const Result part = run({"eval", seq, "--json", dir.file("part.json")});
  ASSERT_EQ(part.status, 0) << part.err;
  EXPECT_NE(part.out.find("the run processed 10 of 40 frames"), std::string::npos) << part.out;
  const auto part_json = nlohmann::json::parse(test::readText(dir.file("part.json")));
  EXPECT_EQ(part_json["tracking"][0]["frames"].get<int>(), 10) << part.out;
  // Bad input: a hand point that is no point, a sequence without results.
  EXPECT_EQ(run({"run", seq, "--hand", "1,2"}).status, 1);
  ASSERT_EQ(run({"synth", dir.file("other"), "--frames", "2", "--width", "64", "--height", "48", "--focal", "80"}).status, 0);
  const Result missing = run({"eval", dir.file("other")});
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.err.find("run 'triact run"), std::string::npos) << missing.err;
}

TEST(Cli, TrainWristLearnsTheWristsErrorAndRunCorrectsWithIt) {
  test::TempDir dir;
  const std::string seq = dir.file("seq");
  ASSERT_EQ(run({"synth", seq, "--frames", "40", "--seed", "22"}).status, 0);
  const std::string model = dir.file("wrist.yaml");
  const Result t = run({"train-wrist", seq, "--out", model});
  ASSERT_EQ(t.status, 0) << t.err;
  EXPECT_NE(t.out.find("wrote " + model), std::string::npos) << t.out;
  const WristModel m = WristModel::load(model);
  EXPECT_GT(m.samples, 20);
  EXPECT_EQ(m.trained_from, std::vector<std::string>{"seq"});

  // On the sequence it learned from, the corrected wrist is nearer the truth than the raw one.
  const auto truth = Sequence::open(seq)->groundTruth();
  ASSERT_EQ(run({"run", seq, "--model", "none", "--wrist-model", "none", "--out", dir.file("raw")}).status, 0);
  const Result c = run({"run", seq, "--model", "none", "--wrist-model", model, "--out", dir.file("corrected")});
  ASSERT_EQ(c.status, 0) << c.err;
  const double raw = scoreTracking("seq", readHandCsv(dir.file("raw/hand.csv")), truth).mean_error_mm;
  const double corrected = scoreTracking("seq", readHandCsv(dir.file("corrected/hand.csv")), truth).mean_error_mm;
  EXPECT_LT(corrected, raw - 1.0) << raw << " -> " << corrected;
  EXPECT_NE(test::readText(dir.file("raw/options.yaml")).find("wrist_model: \"none\""), std::string::npos);
  EXPECT_NE(test::readText(dir.file("corrected/options.yaml")).find("wrist_model: \"" + model + "\""),
            std::string::npos);

  // Bad input: a missing model file, named; a sequence without ground truth to learn from.
  const Result missing = run({"run", seq, "--model", "none", "--wrist-model", dir.file("nope.yaml")});
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.err.find("nope.yaml"), std::string::npos) << missing.err;
  fs::remove(seq + "/groundtruth.csv");
  const Result no_truth = run({"train-wrist", seq, "--out", model});
  EXPECT_EQ(no_truth.status, 1);
  EXPECT_NE(no_truth.err.find("groundtruth.csv"), std::string::npos) << no_truth.err;
}

TEST(Cli, TrainRecogniseAndEvalTheRecognition) {
  test::TempDir dir;
  const std::string seq = dir.file("seq");
  // One whole cycle at quarter size: every state lies wholly inside the sequence.
  ASSERT_EQ(run({"synth", seq, "--frames", "330", "--seed", "5", "--width", "320", "--height", "240", "--focal", "400",
                 "--interruptions", "0"})
                .status,
            0);
  const std::string model = dir.file("model");
  const Result t = run({"train", seq, "--model", model});
  ASSERT_EQ(t.status, 0) << t.err;
  EXPECT_NE(t.out.find("tracked"), std::string::npos) << t.out;  // it tracked the sequence first
  // ... as `triact run` tracks it: with the built-in wrist model, which moves the hand's track.
  const std::string tracked_with = test::readText(seq + "/triact/options.yaml");
  EXPECT_NE(tracked_with.find("wrist_model.yaml.gz\""), std::string::npos) << tracked_with;
  EXPECT_NE(tracked_with.find("hand_track_corrected: 1"), std::string::npos) << tracked_with;
  EXPECT_NE(t.out.find("transfer:plug>screw1"), std::string::npos) << t.out;
  // Trained again, it learns from that run's tracks, and says so when they were tracked otherwise.
  const Result same = run({"train", seq, "--model", dir.file("same")});
  ASSERT_EQ(same.status, 0) << same.err;
  EXPECT_EQ(same.out.find("tracked"), std::string::npos) << same.out;
  EXPECT_EQ(same.out.find("other options"), std::string::npos) << same.out;
  const Result unlike = run({"train", seq, "--model", dir.file("other"), "--wrist-model", "none"});
  ASSERT_EQ(unlike.status, 0) << unlike.err;
  // A note (training's TrainingMessage::kNote) is a line that starts "note: ".
  const size_t note = unlike.out.find("note: the run in " + seq +
                                      "/triact tracked with other options than these: tracker.wrist_model: ");
  ASSERT_NE(note, std::string::npos) << unlike.out;
  EXPECT_TRUE(note == 0 || unlike.out[note - 1] == '\n') << unlike.out;
  EXPECT_NE(unlike.out.find("(now \"none\")"), std::string::npos) << unlike.out;
  for (const char* f : {"model.json", "task.yaml", "references.json", "transfer.yaml", "action.yaml", "known.yaml"})
    EXPECT_TRUE(std::filesystem::exists(model + "/" + f)) << f;
  const Result r = run({"recognise", seq, "--model", model});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string rec = test::readText(seq + "/triact/recognition.csv");
  EXPECT_EQ(rec.substr(0, rec.find('\n')),
            "frame,mode,action,track_id,p_unknown,p_transfer,p_screw1,p_screw2,p_clean,p_plug");
  // The particle filter's seed: the default's result again with --seed 1, another with another seed.
  ASSERT_EQ(run({"recognise", seq, "--model", model, "--seed", "1"}).status, 0);
  EXPECT_EQ(test::readText(seq + "/triact/recognition.csv"), rec);
  ASSERT_EQ(run({"recognise", seq, "--model", model, "--seed", "7"}).status, 0);
  EXPECT_NE(test::readText(seq + "/triact/recognition.csv"), rec);
  ASSERT_EQ(run({"recognise", seq, "--model", model}).status, 0);
  const Result e = run({"eval", seq, "--json", dir.file("eval.json")});
  ASSERT_EQ(e.status, 0) << e.err;
  EXPECT_NE(e.out.find("Table 1"), std::string::npos) << e.out;
  const auto json = nlohmann::json::parse(test::readText(dir.file("eval.json")));
  ASSERT_TRUE(json.contains("recognition"));
  // On its own training sequence the recogniser gets most frames right.
  EXPECT_GT(json["recognition"]["frame_accuracy"].get<double>(), 0.6) << e.out;
  // From the true hand: into triact/true-hand, the run's own results kept; eval reads it with
  // --results, and its hand is the truth.
  const Result truth = run({"recognise", seq, "--model", model, "--true-hand"});
  ASSERT_EQ(truth.status, 0) << truth.err;
  EXPECT_EQ(test::readText(seq + "/triact/recognition.csv"), rec);
  for (const char* f : {"tracks.csv", "hand.csv", "recognition.csv", "segments.csv"})
    EXPECT_TRUE(std::filesystem::exists(seq + "/triact/true-hand/" + f)) << f;
  const Result te = run({"eval", seq, "--results", "triact/true-hand", "--json", dir.file("true.json")});
  ASSERT_EQ(te.status, 0) << te.err;
  const auto tj = nlohmann::json::parse(test::readText(dir.file("true.json")));
  EXPECT_LT(tj["tracking"][0]["mean_error_mm"].get<double>(), 0.1) << te.out;
  EXPECT_GT(tj["recognition"]["frame_accuracy"].get<double>(), 0.6) << te.out;
  EXPECT_EQ(run({"eval", seq, "--results", "triact/none"}).status, 1);
  // A run's options outside their range (the Options panel's) are usage errors, named.
  for (const auto& [flag, value] : std::vector<std::pair<std::string, std::string>>{
           {"--seed", "-1"}, {"--update-rate", "2"}, {"--particles", "0"}}) {
    const Result bad_option = run({"run", seq, "--model", model, flag, value});
    EXPECT_EQ(bad_option.status, 1) << flag;
    EXPECT_EQ(lines(bad_option.err), 1) << bad_option.err;
    EXPECT_NE(bad_option.err.find(flag), std::string::npos) << bad_option.err;
  }
  const Result bad_seed = run({"recognise", seq, "--model", model, "--seed", "-1"});  // the same table's
  EXPECT_EQ(bad_seed.status, 1);
  EXPECT_NE(bad_seed.err.find("--seed"), std::string::npos) << bad_seed.err;
  // A run with the model writes stage 3 too; a broken model is refused with its file named.
  const Result full = run({"run", seq, "--model", model, "--max-frames", "20"});
  ASSERT_EQ(full.status, 0) << full.err;
  EXPECT_TRUE(std::filesystem::exists(seq + "/triact/segments.csv"));
  // Stage 3 again over that run's tracks gives the run's own recognition, to the last digit,
  // over the frames that the run processed.
  const std::string run_rec = test::readText(seq + "/triact/recognition.csv");
  EXPECT_EQ(lines(run_rec), 21);
  ASSERT_EQ(run({"recognise", seq, "--model", model}).status, 0);
  EXPECT_EQ(test::readText(seq + "/triact/recognition.csv"), run_rec);
  // ... and over another results folder of the sequence (a run's --out), read and written there.
  ASSERT_EQ(run({"run", seq, "--model", "none", "--max-frames", "20", "--out", seq + "/r_other"}).status, 0);
  const Result other = run({"recognise", seq, "--model", model, "--results", "r_other"});
  ASSERT_EQ(unlike.status, 0) << unlike.err;
  EXPECT_EQ(test::readText(seq + "/r_other/recognition.csv"), run_rec);
  EXPECT_EQ(test::readText(seq + "/triact/recognition.csv"), run_rec);
  const Result no_results = run({"recognise", seq, "--model", model, "--results", "r_none"});
  EXPECT_EQ(no_results.status, 1);
  EXPECT_NE(no_results.err.find("r_none/tracks.csv"), std::string::npos) << no_results.err;
  // Training from that run learns from its 20 frames only, and says so (here too few for every state).
  const Result partial = run({"train", seq, "--model", dir.file("model20")});
  EXPECT_NE(partial.out.find("note: the run in " + seq + "/triact tracked 20 of 330 frames"), std::string::npos)
      << partial.out;
  test::writeText(model + "/model.json", "{\"format\": \"triact-model\", \"version\": 2}");
  const Result bad = run({"recognise", seq, "--model", model});
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("model.json"), std::string::npos) << bad.err;
  // A run without stage 3 leaves no stale recognition behind.
  ASSERT_EQ(run({"run", seq, "--model", "none", "--max-frames", "10"}).status, 0);
  EXPECT_FALSE(std::filesystem::exists(seq + "/triact/segments.csv"));
}

}  // namespace
}  // namespace triact::cli
