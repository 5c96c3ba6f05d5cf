// The suite reader (bench/suite.h LoadSuite: JSON, every field's checks, the tile fit) on arbitrary bytes, and the
// expansion of a suite that reads (bounded: a suite of many episodes is left unexpanded). Seeds: suites/*.json.
#include <algorithm>

#include "bench/suite.h"
#include "common/error.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = locobench::fuzz::WriteInput(data, size, "suite.json");
  try {
    const locobench::bench::Suite suite = locobench::bench::LoadSuite(path);
    size_t episodes = suite.robots.size() * suite.policies.size() * suite.commands.size() * suite.seeds.size();
    for (const auto& terrain : suite.terrains) episodes *= std::max<size_t>(1, terrain.difficulties.size());
    if (episodes < 100000) locobench::bench::ExpandSuite(suite);
  } catch (const locobench::InputError&) {
  }
  return 0;
}
