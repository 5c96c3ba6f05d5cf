locobench_test(gait_clock_test.cc LIBS locobench_policies)
locobench_test(observation_terms_test.cc LIBS locobench_policies)
add_subdirectory(builtin)
add_subdirectory(neural)
