locobench_test(heightfield_ground_test.cc LIBS locobench_sim)
locobench_test(step_ground_test.cc LIBS locobench_sim)
locobench_test(world_kinematics_test.cc LIBS locobench_sim)
locobench_test(pd_stability_test.cc LIBS locobench_sim)
