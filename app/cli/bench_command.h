#pragma once
// `triact bench`: the speed of each stage on the built-in synthetic scene, in-process (the
// Google Benchmark suite in bench/ measures the same pieces for developers).

#include <iosfwd>

#include "core/pipeline/run_controller.h"

namespace triact::cli {

// Stages 1 and 2 run with `options` (its scene flow and tracker parts).
int runBench(int frames, const PipelineOptions& options, std::ostream& out, std::ostream& err);

}  // namespace triact::cli
