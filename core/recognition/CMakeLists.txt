find_package(OpenCV 4 REQUIRED COMPONENTS ml)
triact_core_library(triact_recognition ldt.cpp features.cpp classifier.cpp model.cpp training.cpp recogniser.cpp
                    segments.cpp)
target_link_libraries(triact_recognition PUBLIC triact_io ${OpenCV_LIBS} nlohmann_json::nlohmann_json)
