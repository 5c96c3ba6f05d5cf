// Shared by the ground tests: a fast touchdown. A 2 cm sphere at 6 m/s moves 3 cm per 5 ms step, so its centre lands
// under the surface within one step.
#pragma once

#include "sim/heightfield_ground.h"

namespace locobench::sim::testing {

inline SphereDropOptions FastTouchdown(GroundShape shape, bool one_sided_contacts) {
  SphereDropOptions options;
  options.radius_m = 0.02;
  options.shape = shape;
  options.initial_down_speed_mps = 6.0;
  options.one_sided_contacts = one_sided_contacts;
  options.timed_steps = 0;
  return options;
}

}  // namespace locobench::sim::testing
