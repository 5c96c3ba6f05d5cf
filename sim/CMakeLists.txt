# The only room that links Bullet (float64 build). Bullet stays PRIVATE: no public header of sim/ includes it.
locobench_room_needs(robots terrains)
file(GLOB sim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(locobench_sim ${sim_sources})
target_link_libraries(locobench_sim PUBLIC locobench_robots locobench_terrains PRIVATE PkgConfig::BULLET)
# Bullet's headers warn under -Wextra; they are third-party.
get_target_property(bullet_includes PkgConfig::BULLET INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(locobench_sim SYSTEM PRIVATE ${bullet_includes})
