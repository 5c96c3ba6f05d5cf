#include "policies/neural/seed_policy.h"

#include "common/error.h"
#include "common/output_file.h"

namespace locobench::policies::neural {

Ask1ActorConfig SeedInitConfig() { return Ask1ActorConfig{}; }

std::string SeedInitOnnxBytes() {
  const Ask1ActorConfig config = SeedInitConfig();
  const Ask1ActorWeights weights = InitAsk1ActorWeights(config, kSeedInitWeightsSeed);
  return WriteAsk1ActorOnnx(
      config, weights,
      {{"weights", "untrained: torch.nn.Linear-style U(±1/sqrt(fan_in)) initialisation from mt19937_64 seed " +
                       std::to_string(kSeedInitWeightsSeed) + ", actor output layer × 0.01"},
       {"architecture", "Ask1 seed paper Table II: history encoder [256,128,64]→32, state estimator [256,128,64]→3, "
                        "actor [256,128,64]→12 tanh, ELU hidden"},
       {"writer", "locobench policies/neural/ask1_actor.cc (OnnxGraphBuilder)"}});
}

void WriteSeedInitPolicy(const std::string& path) { WriteFileAtomically(path, SeedInitOnnxBytes()); }

}  // namespace locobench::policies::neural
