# Google Benchmark programs, each linking what it measures. Never run as tests: figures go in docs/.
add_executable(episode_benchmark episode_benchmark.cc)
target_link_libraries(episode_benchmark PRIVATE locobench_episodes locobench_bench benchmark::benchmark)
add_executable(onnx_benchmark onnx_benchmark.cc)
target_link_libraries(onnx_benchmark PRIVATE locobench_neural locobench_sim benchmark::benchmark)
add_executable(train_update_benchmark train_update_benchmark.cc)
target_link_libraries(train_update_benchmark PRIVATE locobench_train benchmark::benchmark)
add_executable(train_collect_benchmark train_collect_benchmark.cc)
target_link_libraries(train_collect_benchmark PRIVATE locobench_train benchmark::benchmark)
add_executable(stance_force_benchmark stance_force_benchmark.cc)
target_link_libraries(stance_force_benchmark PRIVATE locobench_policies benchmark::benchmark)
add_executable(ground_benchmark ground_benchmark.cc)
target_link_libraries(ground_benchmark PRIVATE locobench_episodes locobench_policies locobench_sim benchmark::benchmark)
set(benchmark_targets episode_benchmark onnx_benchmark ground_benchmark train_update_benchmark train_collect_benchmark
    stance_force_benchmark)
# mujoco_benchmark compares Bullet with MuJoCo and is the only program that links it: built when Debian's
# libmujoco-dev is installed, skipped otherwise. Nothing else may depend on MuJoCo. Found by header and library, not by
# Debian's mujocoConfig.cmake, whose target names a qhull include directory the package does not install.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
find_library(MUJOCO_LIBRARY mujoco)
if(MUJOCO_INCLUDE_DIR AND MUJOCO_LIBRARY)
  add_executable(mujoco_benchmark mujoco_benchmark.cc)
  target_include_directories(mujoco_benchmark SYSTEM PRIVATE ${MUJOCO_INCLUDE_DIR})
  target_link_libraries(mujoco_benchmark PRIVATE locobench_policies locobench_terrains ${MUJOCO_LIBRARY}
                        benchmark::benchmark)
  list(APPEND benchmark_targets mujoco_benchmark)
else()
  message(STATUS "benchmarks/mujoco_benchmark: skipped, MuJoCo not found (apt-get install libmujoco-dev to build it)")
endif()
foreach(target ${benchmark_targets})
  target_compile_definitions(${target} PRIVATE LOCOBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             LOCOBENCH_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
endforeach()
