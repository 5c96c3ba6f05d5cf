# The trainer (design.md "train/"): the paper's networks with hand-written float32 backpropagation (Eigen), Adam, GAE,
# PPO, distillation losses, the Table III reward terms, command and gait sampling, checkpoints. docs/training.md.
locobench_room_needs(robots terrains policies reports)
file(GLOB train_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(locobench_train ${train_sources})
target_link_libraries(locobench_train PUBLIC locobench_neural locobench_terrains locobench_robots
                      PRIVATE locobench_reports Threads::Threads)
if(LOCOBENCH_TRAIN_OPENBLAS)
  target_compile_definitions(locobench_train PRIVATE LOCOBENCH_TRAIN_OPENBLAS)
  target_include_directories(locobench_train PRIVATE /usr/include/x86_64-linux-gnu/openblas-pthread)
  target_link_libraries(locobench_train PRIVATE /usr/lib/x86_64-linux-gnu/openblas-pthread/libopenblas.so)
endif()
