# Policy interface and built-in controllers (builtin/); neural policies (ONNX) build in neural/ as locobench_neural.
file(GLOB policies_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc ${CMAKE_CURRENT_SOURCE_DIR}/builtin/*.cc)
add_library(locobench_policies ${policies_sources})
target_link_libraries(locobench_policies PUBLIC locobench_robots locobench_terrains)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/neural/CMakeLists.txt)
  add_subdirectory(neural)
endif()
