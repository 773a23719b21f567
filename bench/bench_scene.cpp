#include "bench/bench_scene.h"

namespace triact::bench {

const BenchScene& benchScene() {
  static const BenchScene scene = [] {
    synth::SynthOptions o;
    o.frames = 60;
    const synth::SyntheticSequence seq(o);
    BenchScene out;
    out.rig = seq.rig();
    for (int i = 0; i < o.frames; ++i) out.triples.push_back(seq.render(i));
    return out;
  }();
  return scene;
}

}  // namespace triact::bench
