// The shipped untrained seed actor (policies/ask1-seed-init/): its fixed configuration, seed and provenance, so the tool
// that writes it and the test that checks the shipped file agree.
#pragma once

#include <cstdint>
#include <string>

#include "policies/neural/ask1_actor.h"

namespace locobench::policies::neural {

inline constexpr std::uint64_t kSeedInitWeightsSeed = 1;

// Table II with the observation layout of policies/ask1-seed-init/policy.json.
Ask1ActorConfig SeedInitConfig();
// The ONNX bytes of the shipped file (deterministic).
std::string SeedInitOnnxBytes();
// Writes SeedInitOnnxBytes() to path; throws InputError when it cannot.
void WriteSeedInitPolicy(const std::string& path);

}  // namespace locobench::policies::neural
