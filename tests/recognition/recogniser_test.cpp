#include "core/recognition/recogniser.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/recognition/segments.h"
#include "core/util/error.h"
#include "core/recognition/training.h"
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
  // The first window is not yet full: the recogniser starts in safety mode (unknown).
  ASSERT_FALSE(got.empty());
  EXPECT_EQ(got.front(), "unknown");
  got.erase(got.begin());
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

TEST(Recogniser, IsInSafetyModeWithoutTracksAndAfterADroppedFrame) {
  const RecognitionModel model = trainModel({test::scriptedSequence(4, 1, 1)}, TrainingOptions{});
  const TrainingSequence s = test::scriptedSequence(1, -1, 5);
  Recogniser r(model, model.task, s.up, RecognitionOptions{});
  RecognitionFrame f;
  for (int i = 0; i < 30; ++i) f = r.step(s.frames[i], s.times_s[i], {{1, s.points[i]}});
  EXPECT_FALSE(f.safety);
  f = r.step(30, s.times_s[30], {});  // no track
  EXPECT_TRUE(f.safety);
  EXPECT_EQ(f.action, "unknown");
  EXPECT_EQ(f.track_id, -1);
  Recogniser r2(model, model.task, s.up, RecognitionOptions{});
  for (int i = 0; i < 30; ++i) f = r2.step(s.frames[i], s.times_s[i], {{1, s.points[i]}});
  f = r2.step(35, s.times_s[35], {{1, s.points[35]}});  // frames 30-34 dropped
  EXPECT_TRUE(f.safety);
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
  EXPECT_EQ(loaded.references.size(), model.references.size());
  // The loaded classifiers give the same discriminant.
  Window w;
  for (int i = 0; i < model.window; ++i) w.points.push_back(Eigen::Vector3d(300 + 10 * i, 0, 2500)), w.times.push_back(i / 14.0);
  const auto a = model.classifiers.discriminant(w, model.task, {0, -1, 0});
  const auto b = loaded.classifiers.discriminant(w, loaded.task, {0, -1, 0});
  for (size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-9);
  // Another version is refused with a message naming the file.
  std::string json = test::readText(dir.file("model/model.json"));
  json.replace(json.find("\"version\": 1"), 12, "\"version\": 7");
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
