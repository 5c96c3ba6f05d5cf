foreach(test neural_policy observation_spec onnx_model onnx_writer packed_matrix policy_check policy_packages
             seed_actor vector_math)
  locobench_test(${test}_test.cc LIBS locobench_neural)
endforeach()
