find_package(OpenCV 4 REQUIRED COMPONENTS ml)
triact_core_library(triact_tracking target_model.cpp mean_shift.cpp tracker.cpp wrist_model.cpp)
target_link_libraries(triact_tracking PUBLIC triact_sceneflow ${OpenCV_LIBS})
