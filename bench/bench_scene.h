#pragma once
// The frames every stage benchmark runs on: frames 0-59 of the default synthetic scene
// (640x480; a transfer into screwing), rendered once per benchmark process.

#include <vector>

#include "core/synth/generator.h"

namespace triact::bench {

struct BenchScene {
  Rig rig;
  std::vector<synth::FrameTriple> triples;  // frames 0, 1, ... 59
};

const BenchScene& benchScene();

}  // namespace triact::bench
