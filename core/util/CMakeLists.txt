triact_core_library(triact_util error.cpp strings.cpp)
