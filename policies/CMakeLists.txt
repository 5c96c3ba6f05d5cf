# locobench_policies: the Policy interface, the observation catalogue, the gait clock and the built-in controllers
# (builtin/); neural policies (ONNX) build in neural/ as locobench_neural.
locobench_room_needs(robots terrains)
file(GLOB policies_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc ${CMAKE_CURRENT_SOURCE_DIR}/builtin/*.cc)
add_library(locobench_policies ${policies_sources})
target_link_libraries(locobench_policies PUBLIC locobench_robots locobench_terrains)
add_subdirectory(neural)
