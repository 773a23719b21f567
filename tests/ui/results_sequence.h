#pragma once
// A short synthetic sequence with a run's results in SEQ/triact/, as `triact run` leaves
// them after stages 1-2 (no model, so no recognition files): the fixture of the tests of
// what the GUI shows of a run.

#include <memory>
#include <string>

#include "core/io/sequence.h"
#include "core/pipeline/run_controller.h"
#include "core/synth/generator.h"

namespace triact::test {

// The short synthetic sequence alone, without results (what a run from the window starts on).
inline std::string writeSmallSequence(const std::string& dir, int frames = 12, unsigned seed = 3) {
  synth::SynthOptions o;
  o.seed = seed;
  o.frames = frames;
  o.width = 320;
  o.height = 240;
  o.focal_px = 400.0;
  synth::generateSequence(dir, o);
  return dir;
}

inline std::string writeResultsSequence(const std::string& dir, int frames = 12, unsigned seed = 3) {
  writeSmallSequence(dir, frames, seed);
  const PipelineOptions options;
  RunController controller(Sequence::open(dir), options, HandSelection{}, nullptr);
  writeRunResult(dir + "/triact", controller.run(), options, dir);
  return dir;
}

}  // namespace triact::test
