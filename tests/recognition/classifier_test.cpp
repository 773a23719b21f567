#include "core/recognition/classifier.h"

#include <gtest/gtest.h>

#include "core/recognition/training.h"
#include "tests/recognition/scripted_task.h"

namespace triact {
namespace {

TEST(Classifiers, SeparateWindowsOfATransferFromWindowsOfAScrew) {
  const RecognitionModel model = trainModel({test::scriptedSequence(4, 1, 1)}, TrainingOptions{});
  // New windows, other noise.
  const TrainingSequence s = test::scriptedSequence(2, -1, 99);
  double transfer_on_transfer = 0, transfer_on_fasten = 0, fasten_on_fasten = 0;
  int n_transfer = 0, n_fasten = 0;
  Window w;
  for (size_t end = 0; end < s.frames.size(); ++end) {
    if (!windowAt(s.frames, s.times_s, s.points, end, model.window, 2, w)) continue;
    // Windows wholly inside one segment.
    const std::string first = labelAt(s.labels, s.frames[end + 1 - model.window]), last = labelAt(s.labels, s.frames[end]);
    if (first != last) continue;
    const auto d = model.classifiers.discriminant(w, model.task, s.up);  // unknown, transfer, fasten, wipe
    if (last == "transfer") transfer_on_transfer += d[1], ++n_transfer;
    if (last == "fasten") transfer_on_fasten += d[1], fasten_on_fasten += d[2], ++n_fasten;
  }
  ASSERT_GT(n_transfer, 10);
  ASSERT_GT(n_fasten, 10);
  EXPECT_GT(transfer_on_transfer / n_transfer, 0.7);
  EXPECT_LT(transfer_on_fasten / n_fasten, 0.15);
  EXPECT_GT(fasten_on_fasten / n_fasten, 0.7);
}

TEST(Classifiers, MotionFarFromEveryActionLocationIsUnknown) {
  const RecognitionModel model = trainModel({test::scriptedSequence(4, 1, 1)}, TrainingOptions{});
  Window w;
  for (int i = 0; i < model.window; ++i) {
    w.points.push_back(Eigen::Vector3d(-900 + 10 * i, -700, 2400));
    w.times.push_back(i / 14.0);
  }
  const auto d = model.classifiers.discriminant(w, model.task, Eigen::Vector3d(0, -1, 0));
  EXPECT_GT(d[0], 0.7);
  double sum = 0;
  for (double v : d) sum += v;
  EXPECT_NEAR(sum, 1.0, 1e-9);
}

}  // namespace
}  // namespace triact
