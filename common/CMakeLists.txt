add_library(locobench_common error.cc)
target_include_directories(locobench_common PUBLIC ${PROJECT_SOURCE_DIR})
