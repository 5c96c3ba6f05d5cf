# The `locobench` command: every bench/*.cc but main.cc forms locobench_bench, which tests link too.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(REMOVE_ITEM bench_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cc)
add_library(locobench_bench ${bench_sources})
set(bench_libs "")
foreach(lib locobench_sim locobench_policies locobench_neural locobench_metrics locobench_reports)
  if(TARGET ${lib})
    list(APPEND bench_libs ${lib})
  endif()
endforeach()
target_link_libraries(locobench_bench PUBLIC ${bench_libs} CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(locobench_bench PRIVATE LOCOBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           LOCOBENCH_VERSION="${PROJECT_VERSION}" LOCOBENCH_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
                           LOCOBENCH_BULLET_VERSION="${BULLET_VERSION}")
add_executable(locobench main.cc)
target_link_libraries(locobench PRIVATE locobench_bench)
