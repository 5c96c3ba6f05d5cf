foreach(test aggregation compare plots results_dir results_golden results_json summary_trace)
  locobench_test(${test}_test.cc LIBS locobench_reports)
endforeach()
