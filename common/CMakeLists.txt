add_library(locobench_common error.cc json_fields.cc)
target_include_directories(locobench_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(locobench_common PUBLIC nlohmann_json::nlohmann_json)
