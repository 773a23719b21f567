find_package(OpenCV 4 REQUIRED COMPONENTS video optflow)
triact_core_library(triact_sceneflow rectification.cpp block_matcher.cpp stereo.cpp optical_flow.cpp clustering.cpp
                    scene_flow.cpp)
target_link_libraries(triact_sceneflow PUBLIC triact_io ${OpenCV_LIBS})
