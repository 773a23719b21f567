# Each stage is a static library; a stage links only the stages below it
# (util <- geometry <- io <- synth ...). No Qt anywhere under core/.
function(triact_core_library name)
  add_library(${name} STATIC ${ARGN})
  target_include_directories(${name} PUBLIC ${CMAKE_SOURCE_DIR})
endfunction()

add_subdirectory(util)
add_subdirectory(geometry)
add_subdirectory(io)
add_subdirectory(synth)
add_subdirectory(sceneflow)

add_subdirectory(tracking)
add_subdirectory(recognition)
add_subdirectory(eval)
add_subdirectory(pipeline)
