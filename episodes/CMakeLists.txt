# locobench_episodes: the episode engine shared by evaluation (bench/) and training (train/): observation, control
# loop and decimation, randomisation, pushes, spawn, terminations, the EpisodeRecord. Never reports or bench.
locobench_room_needs(sim policies metrics)
file(GLOB episodes_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(locobench_episodes ${episodes_sources})
target_link_libraries(locobench_episodes PUBLIC locobench_sim locobench_policies locobench_metrics)
