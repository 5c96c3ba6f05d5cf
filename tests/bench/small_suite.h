// A suite small enough for tests: one robot, both built-in policies, flat and rough ground, 2 s episodes.
#pragma once

#include <nlohmann/json.hpp>

namespace locobench::bench::testing {

inline nlohmann::json SmallSuite() {
  return nlohmann::json::parse(R"({
    "schema_version": 1,
    "name": "small",
    "robots": ["go1"],
    "policies": ["builtin:stand", "builtin:trot"],
    "terrains": [{"type": "flat"}, {"type": "random_uniform", "difficulties": [0.1, 0.5]}],
    "commands": [{"name": "forward", "vx_mps": 0.4}],
    "seeds": [3, 4],
    "episode_length_s": 2,
    "initial": {"joint_noise_rad": 0.02},
    "randomisation": {"friction": [0.6, 1.0], "push": {"interval_s": 1.0, "max_velocity_mps": 0.3}}
  })");
}

}  // namespace locobench::bench::testing
