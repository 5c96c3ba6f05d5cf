// The JSON sections of an episode's setup that suites and training configs share ("initial", "randomisation",
// "gait"; docs/suites.md), each read and written through one Serialize (common/json_fields.h's archive pattern):
//
//   RandomisationSection section = ToSection(setup.randomisation);
//   ReadJsonObject(j.at("randomisation"), file, "randomisation", &section);
//   setup.randomisation = FromSection(section);
#pragma once

#include <optional>

#include "common/json_fields.h"
#include "episodes/episode_setup.h"
#include "policies/gait_json.h"
#include "policies/policy.h"

namespace locobench::episodes {

template <class Archive>
void Serialize(Archive* a, InitialRandomisation* p) {
  a->Visit("random_yaw", &p->random_yaw);
  a->Visit("joint_noise_rad", &p->joint_noise_rad, Range{0.0, 1.0});
  a->Visit("base_xy_noise_m", &p->base_xy_noise_m, Range{0.0, 10.0});
}

struct PushSection {
  double interval_s = 15.0;       // legged_gym's push_interval_s
  double max_velocity_mps = 1.0;  // legged_gym's max_push_vel_xy
};

template <class Archive>
void Serialize(Archive* a, PushSection* p) {
  a->Visit("interval_s", &p->interval_s, Range{0.02, 3600.0});
  a->Visit("max_velocity_mps", &p->max_velocity_mps, Range{0.0, 10.0});
}

// Randomisation as written in files: pushes are a nested object, absent when there are none.
struct RandomisationSection {
  Randomisation ranges;
  std::optional<PushSection> push;
};

inline RandomisationSection ToSection(const Randomisation& r) {
  RandomisationSection section{r, std::nullopt};
  if (r.push_interval_s > 0.0) section.push = PushSection{r.push_interval_s, r.push_max_velocity_mps};
  return section;
}

inline Randomisation FromSection(const RandomisationSection& section) {
  Randomisation r = section.ranges;
  r.push_interval_s = section.push ? section.push->interval_s : 0.0;
  r.push_max_velocity_mps = section.push ? section.push->max_velocity_mps : 0.0;
  return r;
}

template <class Archive>
void Serialize(Archive* a, RandomisationSection* s) {
  Randomisation& r = s->ranges;
  a->VisitInterval("friction", &r.friction_min, &r.friction_max, Range{0.0, 10.0});
  a->VisitInterval("added_base_mass_kg", &r.added_base_mass_min_kg, &r.added_base_mass_max_kg, Range{-100.0, 100.0});
  a->VisitInterval("motor_strength", &r.motor_strength_min, &r.motor_strength_max, Range{0.0, 10.0});
  a->Nested("push", &s->push);
  a->Visit("observation_noise", &r.observation_noise);
}

}  // namespace locobench::episodes
