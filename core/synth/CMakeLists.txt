triact_core_library(triact_synth texture.cpp primitive.cpp renderer.cpp scene.cpp motion.cpp generator.cpp)
target_link_libraries(triact_synth PUBLIC triact_io nlohmann_json::nlohmann_json)
