// The shipped robots, loaded once per benchmark program: 0 Go1, 1 Ask1.
#pragma once

#include "robots/robot_loader.h"

namespace locobench::benchmarks {

inline const robots::RobotModel& Robot(int index) {
  static const robots::RobotModel go1 = robots::LoadRobot("go1");
  static const robots::RobotModel ask1 = robots::LoadRobot("ask1");
  return index == 0 ? go1 : ask1;
}

}  // namespace locobench::benchmarks
