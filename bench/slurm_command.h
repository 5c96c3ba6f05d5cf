// `locobench slurm SUITE --shards N [--submit]`: writes (and submits) the sbatch job array and merge job of
// bench/slurm_job.h.
#pragma once

#include <CLI/CLI.hpp>

namespace locobench::bench {

void AddSlurmCommand(CLI::App& root);

}  // namespace locobench::bench
