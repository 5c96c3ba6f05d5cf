# locobench_metrics: pure functions of a recorded episode (EpisodeRecord) and aggregates over episodes.
# No Bullet, no policies: only the recorded data (design.md "Rooms").
locobench_room_needs(robots)
file(GLOB metrics_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(locobench_metrics ${metrics_sources})
# locobench_robots for RobotState (plain data and its read-outs: tilt, yaw).
target_link_libraries(locobench_metrics PUBLIC locobench_common locobench_robots Eigen3::Eigen)
