// `locobench merge DIR... --out DIR`: the shards of one suite into one results directory (bench/merge.h).
#pragma once

#include <CLI/CLI.hpp>

namespace locobench::bench {

void AddMergeCommand(CLI::App& root);

}  // namespace locobench::bench
