// Stage 2 speed: one tracker step on the default synthetic scene (the stage-1 result is
// computed in the set-up), reported per frame and per tracked ellipsoid.
#include <benchmark/benchmark.h>

#include <chrono>

#include "core/sceneflow/scene_flow.h"
#include "bench/bench_scene.h"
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
  double tracks = 0, steps = 0, ms = 0;
  for (auto _ : state) {
    state.PauseTiming();
    triact::Tracker tracker(p.scene->rig, triact::TrackerOptions{});
    // Warm up to a steady population of tracks (not timed).
    for (int i = 1; i < 30; ++i) tracker.step(p.sceneflow[i], p.scene->triples[i].images);
    state.ResumeTiming();
    const auto start = std::chrono::steady_clock::now();
    for (int i = 30; i < 60; ++i) {
      const auto f = tracker.step(p.sceneflow[i], p.scene->triples[i].images);
      tracks += f.tracks.size();
      steps += 1;
    }
    ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  }
  state.counters["tracks"] = tracks / steps;
  state.counters["ms_per_frame"] = ms / steps;
  state.counters["ms_per_ellipsoid"] = ms / tracks;
}
BENCHMARK(BM_TrackerStep)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

}  // namespace
