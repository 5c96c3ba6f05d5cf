# The trainer (design.md "train/"): the paper's networks with hand-written float32 backpropagation (Eigen, products in
# OpenBLAS), Adam, GAE, PPO, distillation losses, the Table III reward terms, command and gait sampling, checkpoints;
# the training environments on the episode engine, the DAgger/critic-fit/PPO run, its logs and exported package.
# docs/training.md.
# OpenBLAS (libopenblas-dev): the MLP's matrix products; docs/building.md says why.
locobench_room_needs(robots policies episodes terrains reports)
pkg_check_modules(OPENBLAS REQUIRED IMPORTED_TARGET openblas)
find_package(ZLIB REQUIRED)  # the checkpoint sections' CRC-32
file(GLOB train_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(locobench_train ${train_sources})
target_link_libraries(locobench_train PUBLIC locobench_neural locobench_episodes locobench_robots
                      PRIVATE locobench_reports PkgConfig::OPENBLAS Threads::Threads ZLIB::ZLIB)
