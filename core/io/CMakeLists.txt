triact_core_library(triact_io csv.cpp rig_io.cpp task.cpp labels.cpp label_edits.cpp eaf.cpp groundtruth.cpp sequence.cpp sequence_writer.cpp pfm.cpp ply.cpp yaml.cpp
                    run_results.cpp json_file.cpp)
target_link_libraries(triact_io PUBLIC triact_geometry ${OpenCV_LIBS} nlohmann_json::nlohmann_json PRIVATE pugixml::pugixml)
target_include_directories(triact_io PUBLIC ${OpenCV_INCLUDE_DIRS})
