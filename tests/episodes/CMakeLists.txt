locobench_test(episode_test.cc LIBS locobench_episodes locobench_neural)
locobench_test(observe_test.cc LIBS locobench_episodes)
locobench_test(divergence_test.cc LIBS locobench_episodes)
