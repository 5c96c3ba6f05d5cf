// The gravity every world defaults to. One constant, so that a suite's physics.gravity_mps2 is the only other place a
// value comes from: the simulator, the model-based controllers and the cost of transport all read the world's.
#pragma once

namespace locobench {

// [m/s²], downwards along world −z: legged_gym's, Isaac Gym's and MuJoCo's default.
inline constexpr double kDefaultGravity_mps2 = 9.81;

}  // namespace locobench
