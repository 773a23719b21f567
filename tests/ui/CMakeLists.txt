# Tests of ui/, one file per source file there, in one binary with a QApplication. They
# need a display with GLX for VTK, so each suite runs under its own Xvfb; not "offscreen",
# which has no OpenGL for VTK.
find_package(Qt5 5.15 REQUIRED COMPONENTS Test)

add_executable(ui_test
  ui_test_main.cpp
  camera_overlay_test.cpp
  camera_view_test.cpp
  depth_cloud_test.cpp
  depth_cloud_view_test.cpp
  event_list_test.cpp
  frame_navigator_test.cpp
  hand_error_plot_test.cpp
  label_document_test.cpp
  label_lanes_test.cpp
  likelihood_plot_test.cpp
  model_document_test.cpp
  options_panel_test.cpp
  main_window_test.cpp
  main_window_references_test.cpp
  main_window_labels_test.cpp
  main_window_results_test.cpp
  main_window_run_test.cpp
  main_window_render_test.cpp)
# The pipeline and the generator make the run whose results the window shows.
target_link_libraries(ui_test PRIVATE triact_ui triact_pipeline triact_synth triact_test_support Qt5::Test GTest::gtest)
target_compile_definitions(ui_test PRIVATE
  TRIACT_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  # Failing render tests leave their picture and a difference image here.
  TRIACT_RENDER_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/render_output")

find_program(XVFB_RUN xvfb-run REQUIRED)
foreach(suite CameraOverlayTest CameraOverlayColourTest CameraViewTest DepthCloudTest DepthCloudViewTest
        EventListTest FrameNavigatorTest HandErrorPlotTest LabelDocumentTest LabelLanesTest LikelihoodPlotTest ModelDocumentTest OptionsPanelTest
        MainWindowReferencesTest MainWindowTest MainWindowRecentTest MainWindowEnlargeTest MainWindowScrubTest MainWindowLabelsTest MainWindowResultsTest MainWindowRunTest MainWindowRenderTest)
  add_test(NAME ui.${suite}
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:ui_test> --gtest_filter=${suite}.*)
  # xvfb-run -a picks a free display by looking for lock files, which two starting at
  # once can both pick; one Xvfb at a time avoids that.
  set_tests_properties(ui.${suite} PROPERTIES
    TIMEOUT 300
    RESOURCE_LOCK xvfb
    ENVIRONMENT "QT_QPA_PLATFORM=xcb")
endforeach()

# The GUI's main answers --help without a display.
add_test(NAME triact-gui.help COMMAND $<TARGET_FILE:triact-gui> --help)
set_tests_properties(triact-gui.help PROPERTIES PASS_REGULAR_EXPRESSION "usage: triact-gui \\[SEQ\\]")
