foreach(test mlp_test ppo_test reward_test command_sampler_test export_checkpoint_test point_mass_training_test
             training_environment_test trainer_test terrain_curriculum_test command_curriculum_test)
  locobench_test(${test}.cc LIBS locobench_train)
endforeach()
