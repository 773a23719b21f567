# Speed benchmarks (Google Benchmark). Run: build/bench/triact_bench
add_executable(triact_bench synth_bench.cpp io_bench.cpp sceneflow_bench.cpp tracking_bench.cpp recognition_bench.cpp
               bench_scene.cpp)
target_link_libraries(triact_bench PRIVATE triact_synth triact_sceneflow triact_tracking triact_recognition benchmark::benchmark benchmark::benchmark_main)
