# locobench_common: errors, the data root, reading input files, JSON field reading, the random generator, the velocity command, gravity, SHA-256.
# Below every room.
find_package(OpenSSL REQUIRED)
add_library(locobench_common checked_size.cc data_root.cc error.cc input_file.cc json_fields.cc output_file.cc random.cc sha256.cc utf8.cc velocity_command.cc)
target_include_directories(locobench_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(locobench_common PUBLIC nlohmann_json::nlohmann_json PRIVATE OpenSSL::Crypto)
# The data root's last resort (common/data_root.h): the tree this binary was built from.
target_compile_definitions(locobench_common PRIVATE LOCOBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
