foreach(test dense_qp foot_placement leg_ik policy stance_force terrain_perception)
  locobench_test(${test}_test.cc LIBS locobench_policies)
endforeach()
# Controllers driving a simulated robot: through a bare World, and through the episode engine with metrics.
locobench_test(trot_sim_test.cc LIBS locobench_policies locobench_sim)
locobench_test(trot_walk_test.cc LIBS locobench_policies locobench_episodes locobench_metrics)
