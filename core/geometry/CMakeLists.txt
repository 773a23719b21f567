triact_core_library(triact_geometry camera.cpp rig.cpp ellipsoid.cpp up_estimate.cpp)
target_link_libraries(triact_geometry PUBLIC triact_util Eigen3::Eigen)
