# --- triact-gui (Qt 5 + VTK 9; triact_ui comes from ui/) ---------------------------------
if(TRIACT_BUILD_GUI)
  add_executable(triact-gui gui_main.cpp)
  target_link_libraries(triact-gui PRIVATE triact_ui)
endif()
