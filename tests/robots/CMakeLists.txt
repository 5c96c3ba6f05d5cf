foreach(test mesh_loader robot_loader)
  locobench_test(${test}_test.cc LIBS locobench_robots)
endforeach()
