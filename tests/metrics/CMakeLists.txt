foreach(test directional_success energy_torques_posture foot metric_registry progress_falls statistics tracking)
  locobench_test(${test}_test.cc LIBS locobench_metrics)
endforeach()
