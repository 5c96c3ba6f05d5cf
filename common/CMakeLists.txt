# locobench_common: errors, JSON field reading, the random generator, the velocity command, gravity. Below every room.
add_library(locobench_common error.cc json_fields.cc random.cc velocity_command.cc)
target_include_directories(locobench_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(locobench_common PUBLIC nlohmann_json::nlohmann_json)
