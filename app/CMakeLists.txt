# The command line: a library of subcommands (tests call it) and a thin main.
add_library(triact_cli STATIC cli/commands.cpp cli/progress_printer.cpp cli/stop.cpp cli/sceneflow_commands.cpp cli/tracking_commands.cpp cli/recognition_commands.cpp
            cli/bench_command.cpp)
target_compile_definitions(triact_cli PRIVATE TRIACT_RESOURCE_DIR="${CMAKE_SOURCE_DIR}/resources")
target_link_libraries(triact_cli PUBLIC triact_synth triact_eval triact_pipeline triact_recognition triact_io CLI11::CLI11)
target_include_directories(triact_cli PUBLIC ${CMAKE_SOURCE_DIR})

add_executable(triact triact_main.cpp)
target_link_libraries(triact PRIVATE triact_cli)

# --- triact-gui (Qt 5 + VTK 9; triact_ui comes from ui/) ---------------------------------
if(TRIACT_BUILD_GUI)
  add_executable(triact-gui gui_main.cpp)
  target_link_libraries(triact-gui PRIVATE triact_ui triact_cli)
endif()
