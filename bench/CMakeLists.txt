# Speed benchmarks (Google Benchmark). Run: build/bench/triact_bench
add_executable(triact_bench synth_bench.cpp io_bench.cpp sceneflow_bench.cpp tracking_bench.cpp recognition_bench.cpp
               bench_scene.cpp)
target_link_libraries(triact_bench PRIVATE triact_synth triact_sceneflow triact_tracking triact_recognition benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(triact_bench PRIVATE TRIACT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The window's scrubbing speed; needs a display (xvfb-run -a build/bench/gui_scrub_bench).
if(TRIACT_BUILD_GUI)
  add_executable(gui_scrub_bench gui_scrub_bench.cpp)
  target_link_libraries(gui_scrub_bench PRIVATE triact_ui triact_synth triact_pipeline benchmark::benchmark)
endif()
