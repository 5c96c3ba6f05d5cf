# The `locobench` command: every bench/*.cc but main.cc forms locobench_bench, which tests link too.
locobench_room_needs(episodes reports train)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(REMOVE_ITEM bench_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cc)
add_library(locobench_bench ${bench_sources})
# The commit the binary is built from, for results.json and --version (refreshed at every build).
add_custom_target(locobench_build_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/build_commit.h
          -P ${PROJECT_SOURCE_DIR}/cmake/build_commit.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/build_commit.h)
add_dependencies(locobench_bench locobench_build_commit)
target_include_directories(locobench_bench PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(locobench_bench PUBLIC locobench_episodes locobench_neural locobench_reports locobench_train CLI11::CLI11
                      nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(locobench_bench PRIVATE LOCOBENCH_VERSION="${PROJECT_VERSION}" LOCOBENCH_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
                           LOCOBENCH_BULLET_VERSION="${BULLET_VERSION}")
add_executable(locobench main.cc)
target_link_libraries(locobench PRIVATE locobench_bench)
