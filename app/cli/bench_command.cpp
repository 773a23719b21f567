#include "app/cli/bench_command.h"

#include <chrono>
#include <cstdio>
#include <ostream>

#include "core/sceneflow/scene_flow.h"
#include "core/synth/generator.h"
#include "core/tracking/tracker.h"
#include "core/util/error.h"

namespace triact::cli {

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

}  // namespace

int runBench(int frames, const PipelineOptions& options, std::ostream& out, std::ostream& err) {
  if (frames < 4) throw Error("bench: --frames expects at least 4");
  options.check();
  synth::SynthOptions o;
  o.frames = frames;
  const synth::SyntheticSequence seq(o);
  err << "bench: " << frames << " frame triples of the default synthetic scene (640x480)\n";

  std::vector<synth::FrameTriple> triples;
  auto start = Clock::now();
  for (int f = 0; f < frames; ++f) triples.push_back(seq.render(f));
  const double render_ms = msSince(start) / frames;

  const TrinocularStereo stereo(seq.rig(), options.sceneflow.stereo);
  start = Clock::now();
  for (const auto& t : triples) stereo.compute(t.images);
  const double stereo_ms = msSince(start) / frames;

  OpticalFlow flow(options.sceneflow.flow);
  start = Clock::now();
  for (int f = 1; f < frames; ++f) flow.compute(triples[f].images[0], triples[f - 1].images[0]);
  const double flow_ms = msSince(start) / (frames - 1);

  SceneFlow sceneflow(seq.rig(), options.sceneflow);
  Tracker tracker(seq.rig(), options.tracker);
  // The working hand as `triact run --hand auto` chooses it: its own step (flow, mean shift,
  // the probe down its axis, the still check) is part of stage 2.
  if (triples.front().hand.hasWrist()) tracker.setHandSeed(triples.front().hand.wrist);
  double stage1_ms = 0.0, stage2_ms = 0.0, tracks = 0.0;
  int hand_frames = 0;
  for (const auto& t : triples) {
    start = Clock::now();
    const SceneFlowFrame sf = sceneflow.process(t.frame, t.time_ms, t.images);
    stage1_ms += msSince(start);
    start = Clock::now();
    const TrackerFrame tf = tracker.step(sf, t.images);
    stage2_ms += msSince(start);
    tracks += static_cast<double>(tf.tracks.size());
    hand_frames += tf.hand.has_value();
  }
  char line[256];
  auto row = [&](const char* what, double ms) {
    std::snprintf(line, sizeof(line), "%-44s %8.2f ms\n", what, ms);
    out << line;
  };
  row("render a frame triple (synth)", render_ms);
  row("stereo, both pairs (stage 1)", stereo_ms);
  row("optical flow, DIS (stage 1)", flow_ms);
  row("stage 1 per frame triple", stage1_ms / frames);
  row("stage 2 per frame triple (tracking)", stage2_ms / frames);
  std::snprintf(line, sizeof(line), "%-44s %8.2f ms (%.1f tracks per frame)\n", "stage 2 per tracked ellipsoid",
                tracks > 0 ? stage2_ms / tracks : 0.0, tracks / frames);
  out << line;
  std::snprintf(line, sizeof(line), "%-44s %8.1f fps\n", "stages 1-2", 1000.0 * frames / (stage1_ms + stage2_ms));
  out << line;
  std::snprintf(line, sizeof(line), "%-44s %8d of %d frames\n", "the working hand estimated (stage 2)", hand_frames,
                frames);
  out << line;
  return 0;
}

}  // namespace triact::cli
