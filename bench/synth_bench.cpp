// The generator's speed: one frame triple at 640x480 (the default scene: worker, clutter,
// two distractors), rendering only and with the PNG encoding that `triact synth` does.
#include <benchmark/benchmark.h>

#include <opencv2/imgcodecs.hpp>

#include "core/synth/generator.h"

namespace {

using triact::synth::SynthOptions;
using triact::synth::SyntheticSequence;

const SyntheticSequence& defaultSequence() {
  static const SyntheticSequence seq([] {
    SynthOptions o;
    o.frames = 1000;
    return o;
  }());
  return seq;
}

void BM_RenderFrameTriple(benchmark::State& state) {
  const SyntheticSequence& seq = defaultSequence();
  int frame = 0;
  for (auto _ : state) {
    auto ft = seq.render(frame);
    benchmark::DoNotOptimize(ft.images[0].data);
    frame = (frame + 1) % 1000;
  }
  state.SetLabel("640x480 x 3 cameras");
}
BENCHMARK(BM_RenderFrameTriple)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_RenderAndEncodeFrameTriple(benchmark::State& state) {
  const SyntheticSequence& seq = defaultSequence();
  int frame = 0;
  std::vector<uchar> buffer;
  for (auto _ : state) {
    auto ft = seq.render(frame);
    cv::Mat depth16;
    ft.depth[0].convertTo(depth16, CV_16U);
    for (int c = 0; c < 3; ++c) cv::imencode(".png", ft.images[c], buffer, {cv::IMWRITE_PNG_COMPRESSION, 1});
    cv::imencode(".png", depth16, buffer, {cv::IMWRITE_PNG_COMPRESSION, 1});
    frame = (frame + 1) % 1000;
  }
  state.SetLabel("3 grey PNGs + 16-bit depth PNG");
}
BENCHMARK(BM_RenderAndEncodeFrameTriple)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_PlanSequence(benchmark::State& state) {
  for (auto _ : state) {
    SynthOptions o;
    o.frames = 300;
    SyntheticSequence seq(o);
    benchmark::DoNotOptimize(&seq);
  }
  state.SetLabel("scene, motion plan and static layer of 3 cameras");
}
BENCHMARK(BM_PlanSequence)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
