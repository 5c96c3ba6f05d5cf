locobench_test(room_dependencies_test.cc LIBS locobench_common)
locobench_test(sha256_test.cc LIBS locobench_common)
locobench_test(input_file_test.cc LIBS locobench_common)
locobench_test(checked_size_test.cc LIBS locobench_common)
