#include "bench/slurm_job.h"

#include <regex>
#include <sstream>

#include "common/error.h"

namespace locobench::bench {
namespace {

void CheckNoControlCharacters(const std::string& value, const std::string& option) {
  for (const char c : value) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte == 0x7f) {
      throw InputError(option, "",
                       "holds a control character (byte " + std::to_string(byte) +
                           "), which would break the sbatch script it is written into");
    }
  }
}

// The #SBATCH lines both scripts share.
void CommonDirectives(const SlurmJob& job, std::ostringstream& s) {
  if (!job.partition.empty()) s << "#SBATCH --partition=" << job.partition << "\n";
  if (!job.time_limit.empty()) s << "#SBATCH --time=" << job.time_limit << "\n";
  s << "#SBATCH --ntasks=1\n";
  s << "#SBATCH --open-mode=append\n";
}

// An option's value, when given, must match `syntax`.
void CheckSyntax(const std::string& value, const std::regex& syntax, const std::string& option, const std::string& why) {
  if (!value.empty() && !std::regex_match(value, syntax)) throw InputError(option, "", "'" + value + "' " + why);
}

}  // namespace

void CheckSlurmJob(const SlurmJob& job) {
  CheckNoControlCharacters(job.locobench, "the locobench binary's path");
  CheckNoControlCharacters(job.suite, "SUITE");
  CheckNoControlCharacters(job.suite_name, "the suite's name");
  CheckNoControlCharacters(job.out, "--out");
  CheckNoControlCharacters(job.partition, "--partition");
  CheckNoControlCharacters(job.time_limit, "--time");
  static const std::regex kPartition(R"([A-Za-z0-9_.-]+(,[A-Za-z0-9_.-]+)*)");
  CheckSyntax(job.partition, kPartition, "--partition",
              "is not a Slurm partition name (letters, digits, '_', '-', '.'; several separated by commas)");
  static const std::regex kTime(R"(\d+(:\d{1,2}){0,2}|\d+-\d{1,2}(:\d{1,2}){0,2}|UNLIMITED|INFINITE)");
  CheckSyntax(job.time_limit, kTime, "--time",
              "is not in Slurm's time format: minutes, M:S, H:M:S, D-H, D-H:M, D-H:M:S, UNLIMITED or INFINITE");
}

std::string ShellQuote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::string ShardDirectory(const SlurmJob& job, int index) {
  return job.out + "/shards/" + std::to_string(index) + "-of-" + std::to_string(job.shards);
}

std::string ShardArrayScript(const SlurmJob& job) {
  const std::string n = std::to_string(job.shards);
  std::ostringstream s;
  s << "#!/bin/bash\n";
  s << "# locobench suite '" << job.suite_name << "' as " << n
    << " shards, one array task each (written by `locobench slurm`; docs/scale-out.md).\n";
  s << "#SBATCH --job-name=locobench-" << job.suite_name << "\n";
  s << "#SBATCH --array=1-" << n << "\n";
  s << "#SBATCH --cpus-per-task=" << job.cpus_per_shard << "\n";
  CommonDirectives(job, s);
  s << "#SBATCH --requeue\n";
  s << "#SBATCH --output=" << job.out << "/slurm/shard-%a.log\n";
  s << "set -euo pipefail\n";
  s << "# --resume: a requeued or restarted task keeps the episodes its journal already holds.\n";
  s << "exec " << ShellQuote(job.locobench) << " run " << ShellQuote(job.suite) << " --shard \"${SLURM_ARRAY_TASK_ID}/"
    << n << "\" \\\n";
  s << "  --out " << ShellQuote(job.out + "/shards/") << "\"${SLURM_ARRAY_TASK_ID}-of-" << n
    << "\" --jobs \"${SLURM_CPUS_PER_TASK:-" << job.cpus_per_shard << "}\" --resume --quiet --json\n";
  return s.str();
}

std::string MergeScript(const SlurmJob& job) {
  std::ostringstream s;
  s << "#!/bin/bash\n";
  s << "# Merges the shards of '" << job.suite_name << "' once every array task has succeeded (written by `locobench "
    << "slurm`; submit with --dependency=afterok:ARRAY_JOB_ID).\n";
  s << "#SBATCH --job-name=locobench-" << job.suite_name << "-merge\n";
  s << "#SBATCH --cpus-per-task=1\n";
  CommonDirectives(job, s);
  s << "#SBATCH --kill-on-invalid-dep=yes\n";
  s << "#SBATCH --output=" << job.out << "/slurm/merge.log\n";
  s << "set -euo pipefail\n";
  s << "exec " << ShellQuote(job.locobench) << " merge";
  for (int i = 1; i <= job.shards; ++i) s << " \\\n  " << ShellQuote(ShardDirectory(job, i));
  s << " \\\n  --out " << ShellQuote(job.out) << "\n";
  return s.str();
}

}  // namespace locobench::bench
