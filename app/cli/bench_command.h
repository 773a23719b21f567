#pragma once
// `triact bench`: the speed of each stage on the built-in synthetic scene, in-process (the
// Google Benchmark suite in bench/ measures the same pieces for developers).

#include <iosfwd>

namespace triact::cli {

int runBench(int frames, std::ostream& out, std::ostream& err);

}  // namespace triact::cli
