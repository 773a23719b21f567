// Opening a long sequence must be instant: only the folders are listed, no image is read.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>

#include "core/io/sequence.h"
#include "core/io/sequence_writer.h"

namespace {

// A sequence of 10,000 frames whose image files are empty (open() never reads them).
std::string longSequence() {
  static const std::string dir = [] {
    const std::string d = (std::filesystem::temp_directory_path() / "triact_bench_long_sequence").string();
    std::filesystem::remove_all(d);
    triact::Rig rig;
    triact::SequenceWriter writer(d, rig);
    for (int f = 0; f < 10000; ++f)
      for (const char* cam : {"cam0", "cam1", "cam2"}) {
        char name[32];
        std::snprintf(name, sizeof(name), "/%s/%06d.png", cam, f);
        std::ofstream(d + name);
      }
    return d;
  }();
  return dir;
}

void BM_OpenSequence10000Frames(benchmark::State& state) {
  const std::string dir = longSequence();
  for (auto _ : state) {
    auto seq = triact::Sequence::open(dir);
    benchmark::DoNotOptimize(seq.get());
  }
}
BENCHMARK(BM_OpenSequence10000Frames)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
