// Stage 1 speed per frame triple at 640x480 on the default synthetic scene (worker, clutter,
// two distractors): stereo of both pairs, optical flow, clustering, and the whole stage.
#include <benchmark/benchmark.h>

#include "core/sceneflow/scene_flow.h"
#include "bench/bench_scene.h"

namespace {

using triact::synth::FrameTriple;

struct Frames {
  triact::Rig rig;
  std::vector<FrameTriple> triples;
};

// Frames 10-39 of the shared bench scene: mid-transfer to screwing.
const Frames& frames() {
  static const Frames f = [] {
    const auto& scene = triact::bench::benchScene();
    return Frames{scene.rig, std::vector<FrameTriple>(scene.triples.begin() + 10, scene.triples.begin() + 40)};
  }();
  return f;
}

void BM_TrinocularStereo(benchmark::State& state) {
  const Frames& f = frames();
  const triact::TrinocularStereo stereo(f.rig, triact::StereoOptions{});
  size_t i = 0, points = 0;
  for (auto _ : state) {
    const auto r = stereo.compute(f.triples[i++ % f.triples.size()].images);
    points = r.points.size();
  }
  state.counters["points"] = static_cast<double>(points);
}
BENCHMARK(BM_TrinocularStereo)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_OpticalFlowDis(benchmark::State& state) {
  const Frames& f = frames();
  triact::OpticalFlow flow(triact::OpticalFlowOptions{});
  size_t i = 1;
  for (auto _ : state) {
    const size_t k = 1 + i++ % (f.triples.size() - 1);
    benchmark::DoNotOptimize(flow.compute(f.triples[k].images[0], f.triples[k - 1].images[0]).data);
  }
}
BENCHMARK(BM_OpticalFlowDis)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_SceneFlowFrame(benchmark::State& state) {
  const Frames& f = frames();
  triact::SceneFlow sf(f.rig, triact::SceneFlowOptions{});
  size_t i = 0;
  double objects = 0, moving = 0, n = 0, clustering = 0;
  for (auto _ : state) {
    const FrameTriple& t = f.triples[i % f.triples.size()];
    // Consecutive frames, wrapping around with a reset (no velocity across the wrap).
    if (i % f.triples.size() == 0) sf.reset();
    const auto r = sf.process(t.frame, t.time_ms, t.images);
    ++i;
    if (!r.has_velocity) continue;
    objects += r.objects.size();
    clustering += r.timings.clustering_ms;
    for (const auto& p : r.points) moving += p.moving;
    ++n;
  }
  state.counters["objects"] = n ? objects / n : 0;
  state.counters["moving_points"] = n ? moving / n : 0;
  state.counters["clustering_ms"] = n ? clustering / n : 0;
}
BENCHMARK(BM_SceneFlowFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
