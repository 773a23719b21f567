# The Qt widgets and VTK views of triact-gui. Qt and VTK live only here and in app/;
# the widgets reach the core only through core/io, core/pipeline and core/eval (the events).
find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets OpenGL)
# Export > Video writes with OpenCV's VideoWriter (MJPG in AVI needs no codec library).
find_package(OpenCV 4 REQUIRED COMPONENTS videoio)
# Debian's VTK package needs jsoncpp found first (shared/notes/debian-build.md).
find_package(jsoncpp CONFIG)
find_package(VTK 9 REQUIRED COMPONENTS
  CommonCore
  CommonDataModel
  GUISupportQt
  InteractionStyle
  RenderingAnnotation
  RenderingCore
  RenderingFreeType
  RenderingOpenGL2)

add_library(triact_ui STATIC
  action_palette.cpp
  agreement_view.cpp
  camera_view.cpp
  depth_cloud.cpp
  depth_cloud_view.cpp
  event_list.cpp
  frame_navigator.cpp
  frame_plot.cpp
  frame_prefetcher.cpp
  camera_overlay.cpp
  hand_error_plot.cpp
  label_document.cpp
  label_lanes.cpp
  likelihood_plot.cpp
  main_window.cpp
  model_document.cpp
  options_panel.cpp
  pipeline_thread.cpp
  references_panel.cpp
  retrain_thread.cpp)
set_target_properties(triact_ui PROPERTIES AUTOMOC ON)
target_include_directories(triact_ui PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(triact_ui PUBLIC triact_pipeline triact_eval triact_io Qt5::Widgets Qt5::OpenGL ${VTK_LIBRARIES}
                      opencv_videoio)
# Registers VTK's object factories (OpenGL render window, interactor style, fonts) when
# triact_ui is linked; without it vtkRenderWindow::New() would return nothing usable.
vtk_module_autoinit(TARGETS triact_ui MODULES ${VTK_LIBRARIES})
