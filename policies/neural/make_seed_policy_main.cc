// Writes the seed's actor with deterministic, untrained weights: policies/ask1-seed-init/ask1_seed_init.onnx.
//   locobench_make_seed_policy [OUTPUT.onnx]
// The policy.json beside it is written by hand and checked against this graph by tests/policies/seed_actor_test.cc.
#include <cstdio>
#include <exception>
#include <string>

#include "policies/neural/ask1_actor.h"
#include "policies/neural/seed_policy.h"

int main(int argc, char** argv) {
  using namespace locobench::policies::neural;
  const std::string out = argc > 1 ? argv[1] : std::string(LOCOBENCH_SOURCE_DIR) + "/policies/ask1-seed-init/ask1_seed_init.onnx";
  try {
    WriteSeedInitPolicy(out);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  std::printf("wrote %s\n", out.c_str());
  return 0;
}
