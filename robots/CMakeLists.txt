# locobench_robots: URDF (urdfdom) + meshes (assimp) + robot.json → immutable RobotModel; kinematics; RobotState.
locobench_room_needs(common)
file(GLOB robots_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(locobench_robots ${robots_sources})
target_link_libraries(locobench_robots PUBLIC locobench_common Eigen3::Eigen nlohmann_json::nlohmann_json
                      PRIVATE PkgConfig::URDFDOM assimp::assimp)
