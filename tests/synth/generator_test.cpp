#include "core/synth/generator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <cmath>
#include <opencv2/core.hpp>
#include <set>

#include "core/io/sequence.h"
#include "core/util/error.h"
#include "tests/support/temp_dir.h"

namespace triact::synth {
namespace {

SynthOptions shortOptions(unsigned seed, int frames) {
  SynthOptions o;
  o.seed = seed;
  o.frames = frames;
  return o;
}

TEST(Generator, GroundTruthWristIsWhereTheHandIsRenderedInAllCameras) {
  // Geometry consistency: the wrist projected into each camera lands on the rendered hand or
  // forearm, at the wrist's depth within the size of a hand.
  for (int viewpoint : {0, 5}) {
    SynthOptions o = shortOptions(3, 80);
    o.viewpoint = viewpoint;
    o.person = viewpoint + 1;
    const SyntheticSequence seq(o);
    int checked = 0, agree = 0;
    for (int frame = 0; frame < o.frames; frame += 4) {
      const FrameTriple ft = seq.render(frame);
      for (int c = 0; c < 3; ++c) {
        const Camera& cam = seq.rig().cam(c);
        const Eigen::Vector2d px = cam.project(ft.hand.wrist);
        ASSERT_TRUE(cam.inImage(px, 2.0)) << "wrist outside cam" << c << " at frame " << frame;
        const int u = static_cast<int>(std::lround(px.x())), v = static_cast<int>(std::lround(px.y()));
        const int id = ft.ids[c].at<int16_t>(v, u);
        const double rendered = ft.depth[c].at<float>(v, u), truth = cam.depth(ft.hand.wrist);
        ++checked;
        if ((id == kRightHand || id == kRightForearm) && std::abs(rendered - truth) < 100.0) ++agree;
      }
    }
    // The wrist may be hidden behind the workpiece now and then, but not often.
    EXPECT_GE(agree, 0.85 * checked) << "viewpoint " << viewpoint << ": " << agree << " of " << checked;
  }
}

TEST(Generator, DeterministicForASeed) {
  const SyntheticSequence a(shortOptions(11, 20)), b(shortOptions(11, 20)), c(shortOptions(12, 20));
  const FrameTriple fa = a.render(7), fb = b.render(7), fc = c.render(7);
  for (int cam = 0; cam < 3; ++cam) EXPECT_EQ(cv::norm(fa.images[cam], fb.images[cam], cv::NORM_L1), 0.0);
  EXPECT_GT(cv::norm(fa.images[0], fc.images[0], cv::NORM_L1), 0.0);
  EXPECT_EQ(fa.hand.wrist, fb.hand.wrist);
}

TEST(Generator, SensorNoiseHasTheRequestedSigma) {
  SynthOptions clean = shortOptions(4, 5), noisy = clean;
  clean.noise_sigma = 0.0;
  noisy.noise_sigma = 2.5;
  const FrameTriple a = SyntheticSequence(clean).render(2), b = SyntheticSequence(noisy).render(2);
  cv::Mat diff;
  cv::subtract(b.images[0], a.images[0], diff, cv::noArray(), CV_32F);
  cv::Scalar mean, sd;
  cv::meanStdDev(diff, mean, sd);
  EXPECT_NEAR(sd[0], 2.5, 0.25);
  EXPECT_NEAR(mean[0], 0.0, 0.2);
}

TEST(Generator, LabelsCoverEveryFrameWithTheTaskCycle) {
  SynthOptions o = shortOptions(5, 700);
  o.interruptions = 1;
  const SyntheticSequence seq(o);
  const auto& labels = seq.labels();
  ASSERT_FALSE(labels.empty());
  EXPECT_EQ(labels.front().begin_frame, 0);
  EXPECT_EQ(labels.back().end_frame, 699);
  for (size_t i = 1; i < labels.size(); ++i) {
    EXPECT_EQ(labels[i].begin_frame, labels[i - 1].end_frame + 1);
    EXPECT_NE(labels[i].action, labels[i - 1].action);
  }
  // The working actions come in the order of the cycle, with transfers between them.
  std::vector<std::string> actions;
  std::set<std::string> seen;
  for (const auto& s : labels) {
    seen.insert(s.action);
    if (s.action != "transfer" && s.action != "unknown") actions.push_back(s.action);
  }
  EXPECT_TRUE(seen.count("unknown"));
  ASSERT_GE(actions.size(), 6u);
  for (size_t i = 0; i < actions.size(); ++i) EXPECT_EQ(actions[i], seq.task().cycle[i % 4]);
}

TEST(Generator, EveryTransferTakesTheHandSomewhereElse) {
  // A transfer is the motion from one place to another: the wrist ends it far from where it
  // began. After an interruption the way back is that transfer (it was labelled unknown and
  // followed by a hop in place labelled transfer, which no trajectory shows).
  for (const int seed : {5, 6, 7}) {
    SynthOptions o = shortOptions(seed, 700);
    o.interruptions = 1;
    const SyntheticSequence seq(o);
    int transfers = 0;
    bool after_unknown = false;
    for (size_t i = 0; i < seq.labels().size(); ++i) {
      const auto& s = seq.labels()[i];
      if (s.action != "transfer" || s.end_frame == o.frames - 1) continue;
      ++transfers;
      after_unknown |= i > 0 && seq.labels()[i - 1].action == "unknown";
      const double moved = (seq.handAt(s.end_frame).wrist - seq.handAt(s.begin_frame).wrist).norm();
      EXPECT_GT(moved, 60.0) << "seed " << seed << ": transfer " << s.begin_frame << "-" << s.end_frame;
    }
    EXPECT_GE(transfers, 5);
    EXPECT_TRUE(after_unknown) << "seed " << seed << ": no transfer after the interruption";
  }
}

TEST(Generator, MakesAsManyInterruptionsAsAskedForOrSaysThatTheyDoNotFit) {
  // Before, an interruption went after an action picked by an estimate of their count, and
  // none happened when the pick lay past the last action (3 of the benchmark's 22).
  for (const auto& [frames, interruptions] : {std::pair{420, 1}, std::pair{700, 2}})
    for (const unsigned seed : {3000u, 3002u, 3007u, 2000u, 11u}) {
      SynthOptions o = shortOptions(seed, frames);
      o.interruptions = interruptions;
      const SyntheticSequence seq(o);
      int unknown = 0;
      for (const auto& s : seq.labels()) unknown += s.action == "unknown";
      EXPECT_EQ(unknown, interruptions) << "seed " << seed << ", " << frames << " frames";
      EXPECT_NE(seq.labels().back().action, "unknown") << "seed " << seed;
    }
  SynthOptions o = shortOptions(1, 420);
  o.interruptions = 3;  // 29.9 s: room for 2
  try {
    o.check();
    ADD_FAILURE() << "3 interruptions in 420 frames were accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("--frames 520 or more"), std::string::npos) << e.what();
  }
}

TEST(Generator, SeveralObjectsMoveAtOnce) {
  // Count the objects whose primitives move by more than 3 mm per frame (42 mm/s).
  const SyntheticSequence seq(shortOptions(6, 200));
  double total = 0.0;
  int frames = 0;
  for (int f = 1; f < 200; f += 3) {
    const auto before = seq.dynamicPrimitives(f - 1), now = seq.dynamicPrimitives(f);
    ASSERT_EQ(before.size(), now.size());
    std::set<int> moving;
    for (size_t i = 0; i < now.size(); ++i)
      if ((now[i].center - before[i].center).norm() > 3.0) moving.insert(now[i].object_id);
    total += moving.size();
    ++frames;
  }
  const double mean = total / frames;
  EXPECT_GE(mean, 5.0);
  EXPECT_LE(mean, 8.0);
}

// Share of the worker's clothing silhouette (cam0) that lies within 25 grey levels of the
// background 4 px beside it.
double lowContrastShare(const FrameTriple& ft) {
  const cv::Mat& g = ft.images[0];
  const cv::Mat& id = ft.ids[0];
  int low = 0, all = 0;
  for (int v = 4; v < g.rows - 4; ++v)
    for (int u = 4; u < g.cols - 4; ++u) {
      const int i = id.at<int16_t>(v, u);
      if (i != kTorso && i != kRightUpperArm && i != kLeftUpperArm) continue;
      for (const auto& [du, dv] : {std::pair{4, 0}, std::pair{-4, 0}, std::pair{0, -4}}) {
        if (id.at<int16_t>(v + dv, u + du) < kBench) continue;
        ++all;
        low += std::abs(int(g.at<uchar>(v, u)) - int(g.at<uchar>(v + dv, u + du))) < 25;
      }
    }
  return all ? static_cast<double>(low) / all : 0.0;
}

TEST(Generator, WorkerIsLowContrastAgainstTheBackgroundInParts) {
  for (int person : {0, 8, 9}) {
    SynthOptions o = shortOptions(person + 1, 200);
    o.person = person;
    o.viewpoint = person;
    const SyntheticSequence seq(o);
    for (int f : {0, 90, 180}) EXPECT_GT(lowContrastShare(seq.render(f)), 0.15) << "person " << person << " frame " << f;
  }
}

TEST(Generator, WrittenSequenceReadsBackAsValid) {
  test::TempDir dir;
  SynthOptions o = shortOptions(8, 30);
  o.drop_rate = 0.2;
  o.width = 320;
  o.height = 240;
  o.focal_px = 400;
  generateSequence(dir.path(), o);
  const auto seq = Sequence::open(dir.path());
  EXPECT_TRUE(seq->checkImages().empty());
  EXPECT_TRUE(seq->hasTask());
  EXPECT_LT(seq->numFrames(), 30u);  // some frames dropped
  EXPECT_EQ(seq->numDepthFrames(), seq->numFrames());
  EXPECT_EQ(seq->groundTruth().size(), seq->numFrames());
  EXPECT_EQ(seq->labels().back().end_frame, 29);
  EXPECT_NEAR(seq->rig().baseline(0, 1), 150.0, 1e-6);
  const SyntheticSequence again(o);
  // The depth file holds the rendered depth, to the millimetre.
  const FrameTriple ft = again.render(seq->frames()[1]);
  const cv::Mat depth = seq->depth(seq->frames()[1]);
  EXPECT_NEAR(depth.at<uint16_t>(120, 160), ft.depth[0].at<float>(120, 160), 0.51);
}

TEST(Generator, NeverWritesOverAFolderItDidNotMake) {
  test::TempDir dir;
  test::writeText(dir.file("mine/notes.txt"), "precious");
  SynthOptions o = shortOptions(1, 2);
  o.width = 64;
  o.height = 48;
  o.focal_px = 80;
  try {
    generateSequence(dir.file("mine"), o);
    ADD_FAILURE() << "no error";
  } catch (const triact::Error& e) {
    EXPECT_NE(std::string(e.what()).find("was not written by the generator"), std::string::npos) << e.what();
  }
  EXPECT_EQ(test::readText(dir.file("mine/notes.txt")), "precious");
  // Its own output it regenerates, and records the options and completion.
  generateSequence(dir.file("seq"), o);
  o.seed = 2;
  generateSequence(dir.file("seq"), o);
  const std::string info = test::readText(dir.file("seq/synth.json"));
  EXPECT_NE(info.find("\"complete\": true"), std::string::npos) << info;
  EXPECT_NE(info.find("\"seed\": 2"), std::string::npos) << info;
}

TEST(Generator, PartnersOnEitherSide) {
  for (bool left : {false, true})
    for (bool above : {false, true}) {
      SynthOptions o = shortOptions(3, 2);
      o.partner_left = left;
      o.partner_above = above;
      const Rig rig = SyntheticSequence(o).rig();
      const Eigen::Vector3d c1 = rig.cam(0).toCamera(rig.cam(1).center()), c2 = rig.cam(0).toCamera(rig.cam(2).center());
      EXPECT_NEAR(c1.x(), left ? -150.0 : 150.0, 1.0);
      EXPECT_NEAR(c2.y(), above ? -150.0 : 150.0, 1.0);
      EXPECT_EQ(partnerDirection(rig, 1), left ? "left of" : "right of");
      EXPECT_EQ(partnerDirection(rig, 2), above ? "above" : "below");
    }
}

TEST(Generator, RolledRigSeesTheSameSceneTurned) {
  // An ideal rig without noise, rolled by 180 degrees: cam0's image is the upright one turned
  // round, and the ground truth and task turn with the world (cam0's frame).
  SynthOptions o = shortOptions(4, 2);
  o.ideal_rig = true;
  o.noise_sigma = 0.0;
  const SyntheticSequence upright(o);
  o.roll_deg = 180.0;
  const SyntheticSequence rolled(o);
  cv::Mat turned;
  cv::rotate(upright.render(1).images[0], turned, cv::ROTATE_180);
  cv::Mat diff;
  cv::absdiff(turned, rolled.render(1).images[0], diff);
  EXPECT_LT(cv::mean(diff)[0], 1.0);
  const Eigen::Vector3d w = upright.handAt(1).wrist, wr = rolled.handAt(1).wrist;
  EXPECT_TRUE(wr.isApprox(Eigen::Vector3d(-w.x(), -w.y(), w.z()), 1e-9));
  EXPECT_TRUE(rolled.up().isApprox(Eigen::Vector3d(-upright.up().x(), -upright.up().y(), upright.up().z()), 1e-9));
  ASSERT_TRUE(rolled.rig().up);
  EXPECT_NEAR(uprightRoll(rolled.rig().cam(0), *rolled.rig().up), 3.14159265358979323846, 1e-9);
  // A quarter turn: up points right in cam0's image (the content turned clockwise).
  o.roll_deg = 90.0;
  const Eigen::Vector3d up_in_cam0 = SyntheticSequence(o).up();
  EXPECT_GT(up_in_cam0.x(), 0.9);
}

TEST(Generator, FrameRatesAndImageSizes) {
  SynthOptions o = shortOptions(5, 4);
  o.frame_interval_ms = 1000.0 / 30.0;
  o.width = 1280;
  o.height = 960;
  const SyntheticSequence seq(o);
  EXPECT_NEAR(seq.rig().cam(0).fx(), 1600.0, 1600.0 * 0.005);  // the same field of view as 640 x 480 at 800 px
  EXPECT_EQ(seq.render(3).images[1].size(), cv::Size(1280, 960));
  EXPECT_NEAR(seq.render(3).time_ms, 100.0, 1e-9);
  // The worker moves as in real time: the hand's path over a second is the same at 10 fps.
  SynthOptions slow = shortOptions(5, 11);
  slow.frame_interval_ms = 100.0;
  const SyntheticSequence ten(slow);
  SynthOptions fast = shortOptions(5, 37);  // the same 1.3 s planned
  fast.frame_interval_ms = 1000.0 / 30.0;
  const SyntheticSequence thirty(fast);
  EXPECT_LT((ten.handAt(10).wrist - thirty.handAt(30).wrist).norm(), 1e-6);
  o = shortOptions(5, 4);
  o.frame_interval_ms = 5.0;
  EXPECT_THROW(o.check(), triact::Error);
  o.frame_interval_ms = 71.0;
  o.roll_deg = std::nan("");
  EXPECT_THROW(o.check(), triact::Error);
}

TEST(Generator, UpIsWrittenUnlessAskedNot) {
  test::TempDir dir;
  SynthOptions o = shortOptions(6, 2);
  o.width = 160;
  o.height = 120;
  o.roll_deg = 30.0;
  generateSequence(dir.file("with"), o);
  const auto with = Sequence::open(dir.file("with"));
  ASSERT_TRUE(with->rig().up);
  EXPECT_TRUE(with->rig().up->isApprox(SyntheticSequence(o).up(), 1e-9));
  o.write_up = false;
  generateSequence(dir.file("without"), o);
  EXPECT_FALSE(Sequence::open(dir.file("without"))->rig().up);
}

TEST(Generator, BadOptionsAreRejected) {
  SynthOptions o;
  o.frames = 0;
  EXPECT_THROW(o.check(), triact::Error);
  o = SynthOptions{};
  o.noise_sigma = -1;
  EXPECT_THROW(o.check(), triact::Error);
  o = SynthOptions{};
  o.distractors = 7;
  EXPECT_THROW(SyntheticSequence{o}, triact::Error);
}

TEST(BenchmarkSet, FollowsThePapersProtocol) {
  const auto set = benchmarkSet();
  std::set<int> track_persons, train_persons, test_persons, test_viewpoints;
  int tracks = 0, trains = 0, tests = 0, rigs = 0;
  std::set<std::string> mountings;
  for (const auto& e : set) {
    const std::string kind = e.name.substr(0, e.name.find('_'));
    if (kind == "track") {
      ++tracks;
      track_persons.insert(e.options.person);
      EXPECT_GE(e.options.frames, 300);
    } else if (kind == "train") {
      ++trains;
      train_persons.insert(e.options.person);
    } else if (kind == "test") {
      ++tests;
      test_persons.insert(e.options.person);
      test_viewpoints.insert(e.options.viewpoint);
    } else if (kind == "rig") {
      ++rigs;
      const auto& o = e.options;
      mountings.insert(std::to_string(o.partner_left) + std::to_string(o.partner_above) + std::to_string(o.roll_deg) +
                       std::to_string(o.frame_interval_ms) + std::to_string(o.width));
    }
  }
  EXPECT_EQ(rigs, 6);
  EXPECT_EQ(mountings.size(), 6u);  // each of its own kind
  EXPECT_EQ(tracks, 9);
  EXPECT_EQ(trains, 2);
  EXPECT_EQ(tests, 20);
  EXPECT_EQ(track_persons.size(), 5u);
  EXPECT_EQ(train_persons.size(), 2u);
  EXPECT_EQ(test_persons.size(), 8u);
  EXPECT_EQ(test_viewpoints.size(), 20u);
  for (int p : train_persons) EXPECT_FALSE(test_persons.count(p));  // teachers are not tested
}

}  // namespace
}  // namespace triact::synth
