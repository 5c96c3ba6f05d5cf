// A suite as a Slurm job (`locobench slurm`, docs/scale-out.md): an sbatch job array with one task per shard, and a
// merge job that runs once every task has succeeded. Both scripts are plain sbatch files a user can read, edit and
// submit by hand.
//
// Layout under the output directory OUT:
//   OUT/slurm/shards.sbatch, OUT/slurm/merge.sbatch   the scripts
//   OUT/slurm/shard-<I>.log, OUT/slurm/merge.log      their output (appended across requeues)
//   OUT/shards/<I>-of-<N>/                            each shard's results directory (with its journal)
//   OUT/results.json, summary.md, traces/, plots/     the merged results
#pragma once

#include <string>

namespace locobench::bench {

struct SlurmJob {
  std::string locobench;  // absolute path of the locobench binary the tasks run
  std::string suite;      // absolute path of the suite file
  std::string suite_name;
  std::string out;  // absolute output directory
  int shards = 1;
  int cpus_per_shard = 1;  // one worker thread per CPU
  std::string partition;   // empty: the cluster's default
  std::string time_limit;  // per task, in Slurm's format ("30", "1:00:00"); empty: the partition's default
};

// InputError naming the option unless every value can be written into a script as it is: no control character in any
// of them (a newline would start a shell line and end the #SBATCH block), --partition a comma-separated list of
// Slurm names (letters, digits, '_', '-', '.'), --time in one of Slurm's formats (M, M:S, H:M:S, D-H, D-H:M,
// D-H:M:S, UNLIMITED, INFINITE).
void CheckSlurmJob(const SlurmJob& job);

// OUT/shards/<index>-of-<count>: where shard `index` writes.
std::string ShardDirectory(const SlurmJob& job, int index);

// The job array: task I runs `locobench run SUITE --shard I/N --resume` into its shard directory. --requeue lets Slurm
// restart a task that was preempted or whose node failed; --resume keeps what its journal already holds.
std::string ShardArrayScript(const SlurmJob& job);

// The merge job, submitted with --dependency=afterok:<array job id>.
std::string MergeScript(const SlurmJob& job);

// Shell single-quoting: the text as one word.
std::string ShellQuote(const std::string& text);

}  // namespace locobench::bench
