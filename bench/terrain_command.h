// `locobench terrain`: generates one terrain, prints its size, height range, resolved parameters and measured
// statistics; optionally writes a PNG picture and a JSON record.
#pragma once

#include <CLI/CLI.hpp>

namespace locobench::bench {

void AddTerrainCommand(CLI::App& root);

}  // namespace locobench::bench
