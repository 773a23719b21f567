// Stage 3 speed: one recogniser step (N = 500 particles, M = 100) over 6 tracks, with the
// model of the scripted two-action task of the tests (the cost is in the particles, the
// windows' classifiers and the LDT matches, not in the task's size).
#include <benchmark/benchmark.h>

#include "core/recognition/recogniser.h"
#include "core/recognition/training.h"
#include "tests/recognition/scripted_task.h"

namespace triact {
namespace {

void BM_RecogniserStep6Tracks(benchmark::State& state) {
  const TrainingSequence s = test::scriptedSequence(4, 1, 1);
  const RecognitionModel model = trainModel({s}, TrainingOptions{});
  Recogniser recogniser(model, model.task, s.up, RecognitionOptions{});
  size_t i = 0;
  for (auto _ : state) {
    const size_t k = i % s.points.size();
    std::vector<TrackPosition> tracks = {{1, s.points[k]}};
    for (int t = 2; t <= 6; ++t)
      tracks.push_back({t, s.points[(k + 37 * t) % s.points.size()] + Eigen::Vector3d(0, -200.0 * t, 100.0 * t)});
    benchmark::DoNotOptimize(recogniser.step(static_cast<int>(i), i / 14.0, tracks, 1));  // track 1 is stage 2's hand
    ++i;
  }
}
BENCHMARK(BM_RecogniserStep6Tracks)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace triact
