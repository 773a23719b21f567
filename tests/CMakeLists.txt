include(GoogleTest)

# triact_test(NAME SOURCES... LIBS ...): one test binary, its tests registered with ctest.
function(triact_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE TRIACT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

add_library(triact_test_support STATIC support/temp_dir.cpp support/tiny_sequence.cpp
            support/pattern_sequence.cpp support/baseline_image.cpp)
target_link_libraries(triact_test_support PUBLIC triact_io)

triact_test(geometry_test SOURCES geometry/camera_test.cpp geometry/rig_test.cpp geometry/ellipsoid_test.cpp
            LIBS triact_geometry ${OpenCV_LIBS})
triact_test(io_test SOURCES io/csv_test.cpp io/rig_io_test.cpp io/task_test.cpp io/labels_test.cpp
            io/groundtruth_test.cpp io/sequence_test.cpp io/run_results_test.cpp
            io/label_edits_test.cpp io/eaf_test.cpp
            LIBS triact_io triact_test_support)
triact_test(synth_test SOURCES synth/texture_test.cpp synth/primitive_test.cpp synth/renderer_test.cpp
            synth/scene_test.cpp synth/generator_test.cpp
            LIBS triact_synth triact_test_support)
triact_test(cli_test SOURCES app/cli_test.cpp LIBS triact_cli triact_test_support)
triact_test(util_test SOURCES util/statistics_test.cpp LIBS triact_util)
triact_test(eval_test SOURCES eval/tracking_events_test.cpp eval/tracking_eval_test.cpp LIBS triact_eval)


if(TRIACT_BUILD_GUI)
  add_subdirectory(ui)
endif()
triact_test(sceneflow_test SOURCES sceneflow/rectification_test.cpp sceneflow/block_matcher_test.cpp
            sceneflow/stereo_test.cpp sceneflow/optical_flow_test.cpp sceneflow/clustering_test.cpp
            sceneflow/scene_flow_test.cpp sceneflow/mounting_test.cpp
            LIBS triact_sceneflow triact_synth triact_test_support)
triact_test(tracking_test SOURCES tracking/target_model_test.cpp tracking/mean_shift_test.cpp tracking/tracker_test.cpp
            tracking/wrist_model_test.cpp
            LIBS triact_tracking triact_synth triact_test_support)
triact_test(recognition_test SOURCES recognition/ldt_test.cpp recognition/classifier_test.cpp
            recognition/recogniser_test.cpp recognition/recognition_eval_test.cpp recognition/training_test.cpp
            LIBS triact_recognition triact_eval triact_test_support)
triact_test(pipeline_test SOURCES pipeline/project_test.cpp pipeline/recognition_run_test.cpp pipeline/option_table_test.cpp
            pipeline/hand_handover_test.cpp pipeline/mounting_run_test.cpp
            LIBS triact_pipeline triact_synth triact_test_support)
