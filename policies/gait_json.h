// The "gait" object of suites, policy entries and policy packages (docs/suites.md "gait", docs/policies.md
// "training"): a GaitCommand read and written through one Serialize (common/json_fields.h's archive pattern).
// Reading overlays: fields the object leaves out keep the value they had, which is how a package's, a suite's and a
// policy entry's gaits are laid over one another field by field.
#pragma once

#include "common/json_fields.h"
#include "policies/policy.h"

namespace locobench::policies {

template <class Archive>
void Serialize(Archive* a, GaitCommand* g) {
  a->Visit("frequency_hz", &g->frequency_hz, Range{0.1, 10.0});
  a->Visit("phase_offsets", &g->phase_offsets, Range{-1.0, 1.0});
  a->Visit("stance_ratio", &g->stance_ratio, Range{0.05, 0.95});
  a->Visit("body_height_m", &g->body_height_m, Range{0.0, 2.0});
  a->Visit("swing_height_m", &g->swing_height_m, Range{0.0, 1.0});
  a->Visit("start_s", &g->start_s, Range{0.0, 3600.0});
}

}  // namespace locobench::policies
