# Google Benchmark programs, each linking what it measures. Never run as tests: figures go in docs/.
add_executable(episode_benchmark episode_benchmark.cc)
target_link_libraries(episode_benchmark PRIVATE locobench_episodes locobench_bench benchmark::benchmark)
add_executable(onnx_benchmark onnx_benchmark.cc)
target_link_libraries(onnx_benchmark PRIVATE locobench_neural locobench_sim benchmark::benchmark)
add_executable(train_update_benchmark train_update_benchmark.cc)
target_link_libraries(train_update_benchmark PRIVATE locobench_train benchmark::benchmark)
foreach(target episode_benchmark onnx_benchmark train_update_benchmark)
  target_compile_definitions(${target} PRIVATE LOCOBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             LOCOBENCH_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
endforeach()
