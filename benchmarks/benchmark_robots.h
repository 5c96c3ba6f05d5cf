// The shipped robots, loaded once per benchmark program (0 Go1, 1 Ask1), and builtin:trot with its shipped tuning.
// LOCOBENCH_SOURCE_DIR comes from benchmarks/CMakeLists.txt.
#pragma once

#include <memory>

#include "policies/builtin/builtin_policy.h"
#include "robots/robot_loader.h"

namespace locobench::benchmarks {

inline const robots::RobotModel& Robot(int index) {
  static const robots::RobotModel go1 = robots::LoadRobot("go1");
  static const robots::RobotModel ask1 = robots::LoadRobot("ask1");
  return index == 0 ? go1 : ask1;
}

inline std::unique_ptr<policies::Policy> Trot(const robots::RobotModel& robot) {
  return policies::builtin::MakeBuiltinPolicy("trot", robot,
                                              policies::builtin::LoadBuiltinParams(LOCOBENCH_SOURCE_DIR, robot.name()));
}

}  // namespace locobench::benchmarks
