// Stage 2 speed: one tracker step on the default synthetic scene (the stage-1 result is
// computed in the set-up), reported per frame and per tracked ellipsoid. BM_TrackerStep/hand:1
// tracks the working hand as well, seeded at frame 0's true wrist as `triact run --hand auto`
// does: the hand's own step (its flow, mean shift and probe down its axis, the still check)
// is what /hand:1 adds to /hand:0.
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>

#include "bench/bench_scene.h"
#include "core/sceneflow/scene_flow.h"
#include "core/tracking/tracker.h"

namespace {

struct Prepared {
  const triact::bench::BenchScene* scene;
  std::vector<triact::SceneFlowFrame> sceneflow;  // stage 1 of each frame
};

const Prepared& prepared() {
  static const Prepared p = [] {
    Prepared out{&triact::bench::benchScene(), {}};
    triact::SceneFlow sf(out.scene->rig, triact::SceneFlowOptions{});
    for (const auto& t : out.scene->triples) out.sceneflow.push_back(sf.process(t.frame, t.time_ms, t.images));
    return out;
  }();
  return p;
}

void BM_TrackerStep(benchmark::State& state) {
  const Prepared& p = prepared();
  const bool with_hand = state.range(0) != 0;
  double tracks = 0, steps = 0, ms = 0, hand_frames = 0;
  for (auto _ : state) {
    state.PauseTiming();
    triact::Tracker tracker(p.scene->rig, triact::TrackerOptions{});
    if (with_hand) tracker.setHandSeed(p.scene->triples[0].hand.wrist);
    // Warm up to a steady population of tracks (not timed).
    for (int i = 1; i < 30; ++i) tracker.step(p.sceneflow[i], p.scene->triples[i].images);
    state.ResumeTiming();
    const auto start = std::chrono::steady_clock::now();
    for (int i = 30; i < 60; ++i) {
      const auto f = tracker.step(p.sceneflow[i], p.scene->triples[i].images);
      tracks += f.tracks.size();
      steps += 1;
      hand_frames += f.hand.has_value();
    }
    ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  }
  state.counters["tracks"] = tracks / steps;
  state.counters["ms_per_frame"] = ms / steps;
  state.counters["ms_per_ellipsoid"] = ms / tracks;
  if (with_hand) state.counters["hand_frames"] = hand_frames / steps;  // 1: a hand estimate in every frame
}
BENCHMARK(BM_TrackerStep)->ArgName("hand")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

// The wrist model's correction of one frame's hand estimate (what it adds to a tracker step
// with the hand): the features of the frame's moving points around the palm, and the three
// forests of the built-in model, resources/hand/wrist_model.yaml.gz.
void BM_WristCorrection(benchmark::State& state) {
  const std::string path = std::string(TRIACT_SOURCE_DIR) + "/resources/hand/wrist_model.yaml.gz";
  if (!std::filesystem::exists(path)) {
    state.SkipWithError("no resources/hand/wrist_model.yaml.gz");
    return;
  }
  const triact::WristModel model = triact::WristModel::load(path);
  const Prepared& p = prepared();
  const auto& sf = p.sceneflow[40];
  triact::WristState hand;
  hand.palm = p.scene->triples[40].hand.wrist;
  hand.axis = Eigen::Vector3d(0.0, -1.0, 0.0);
  const triact::TrackerOptions options;
  double sum = 0.0;
  for (auto _ : state) {
    const Eigen::VectorXd f =
        triact::wristFeatures(model.grid(), hand, sf.points, options.hand_halo_change, p.scene->rig.cam(0));
    sum += model.correction(f).norm();
  }
  benchmark::DoNotOptimize(sum);
  state.counters["points"] = static_cast<double>(sf.points.size());
}
BENCHMARK(BM_WristCorrection)->Unit(benchmark::kMicrosecond);

}  // namespace
