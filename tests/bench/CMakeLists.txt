foreach(test cli runner stand suite)
  locobench_test(${test}_test.cc LIBS locobench_bench)
endforeach()
target_compile_definitions(bench_cli_test PRIVATE LOCOBENCH_CLI="$<TARGET_FILE:locobench>")
