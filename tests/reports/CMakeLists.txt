foreach(test aggregation compare compare_output gate_rules junit plots results_dir results_golden results_json summary_trace)
  locobench_test(${test}_test.cc LIBS locobench_reports)
endforeach()
