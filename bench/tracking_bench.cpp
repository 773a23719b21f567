// Stage 2 speed: one tracker step on the default synthetic scene (the stage-1 result is
// computed in the set-up), reported per frame and per tracked ellipsoid.
#include <benchmark/benchmark.h>

#include <chrono>

#include "core/sceneflow/scene_flow.h"
#include "core/synth/generator.h"
#include "core/tracking/tracker.h"

namespace {

struct Prepared {
  triact::Rig rig;
  std::vector<triact::synth::FrameTriple> triples;
  std::vector<triact::SceneFlowFrame> sceneflow;
};

const Prepared& prepared() {
  static const Prepared p = [] {
    triact::synth::SynthOptions o;
    o.frames = 60;
    const triact::synth::SyntheticSequence seq(o);
    Prepared out;
    out.rig = seq.rig();
    triact::SceneFlow sf(out.rig, triact::SceneFlowOptions{});
    for (int i = 0; i < 60; ++i) {
      out.triples.push_back(seq.render(i));
      out.sceneflow.push_back(sf.process(i, out.triples.back().time_ms, out.triples.back().images));
    }
    return out;
  }();
  return p;
}

void BM_TrackerStep(benchmark::State& state) {
  const Prepared& p = prepared();
  double tracks = 0, steps = 0, ms = 0;
  for (auto _ : state) {
    state.PauseTiming();
    triact::Tracker tracker(p.rig, triact::TrackerOptions{});
    // Warm up to a steady population of tracks (not timed).
    for (int i = 1; i < 30; ++i) tracker.step(p.sceneflow[i], p.triples[i].images);
    state.ResumeTiming();
    const auto start = std::chrono::steady_clock::now();
    for (int i = 30; i < 60; ++i) {
      const auto f = tracker.step(p.sceneflow[i], p.triples[i].images);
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
