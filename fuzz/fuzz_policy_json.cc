// policy.json (policies/neural/policy_spec.h) on arbitrary bytes. Seeds: policies/*/policy.json.
#include "common/error.h"
#include "fuzz_input.h"
#include "policies/neural/policy_spec.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = locobench::fuzz::WriteInput(data, size, "policy.json");
  try {
    locobench::policies::neural::LoadPolicySpec(path);
  } catch (const locobench::InputError&) {
  }
  return 0;
}
