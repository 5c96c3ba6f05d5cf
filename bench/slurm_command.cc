#include "bench/slurm_command.h"

#include <array>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "bench/command.h"
#include "bench/slurm_job.h"
#include "bench/suite.h"
#include "common/error.h"
#include "common/output_file.h"

namespace locobench::bench {
namespace {

namespace fs = std::filesystem;

struct SlurmArgs {
  std::string suite;
  int shards = 0;
  std::string partition;
  std::string time_limit;
  std::string out;
  int cpus_per_shard = 1;
  bool submit = false;
  bool json_output = false;
};

void WriteScript(const fs::path& path, const std::string& text) {
  WriteFileAtomically(path.string(), text);
  fs::permissions(path, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec, fs::perm_options::add);
}

// Runs `sbatch --parsable ARGS` and returns the job id it prints; on failure, prints sbatch's output and exits 1.
std::string Sbatch(const std::string& args) {
  const std::string command = "sbatch --parsable " + args + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) throw std::runtime_error("cannot start sbatch");
  std::string output;
  std::array<char, 4096> buffer{};
  while (fgets(buffer.data(), buffer.size(), pipe) != nullptr) output += buffer.data();
  const int status = pclose(pipe);
  const std::string id = output.substr(0, output.find_first_of(";\n"));  // "ID" or "ID;CLUSTER"
  if (status != 0 || id.empty() || id.find_first_not_of("0123456789") != std::string::npos) {
    std::cerr << "error: " << command << " failed:\n" << output;
    throw CLI::RuntimeError(1);
  }
  return id;
}

void SlurmCommand(const SlurmArgs& args) {
  const std::string suite_path = ResolveSuiteArgument(args.suite);
  const Suite suite = LoadSuite(suite_path);  // a bad suite stops here, before any script is written
  const size_t episodes = ExpandSuite(suite).size();
  SlurmJob job;
  job.locobench = fs::read_symlink("/proc/self/exe").string();
  job.suite = fs::absolute(suite_path).lexically_normal().string();
  job.suite_name = suite.name;
  job.out = fs::absolute(args.out.empty() ? "results/" + suite.name : args.out).lexically_normal().string();
  while (job.out.size() > 1 && job.out.back() == '/') job.out.pop_back();
  if (job.out.find_first_of(" \t\n'\"") != std::string::npos) {
    throw InputError("--out", "", "'" + job.out + "': #SBATCH --output cannot hold whitespace or quotes");
  }
  job.shards = args.shards;
  job.cpus_per_shard = args.cpus_per_shard;
  job.partition = args.partition;
  job.time_limit = args.time_limit;
  CheckSlurmJob(job);
  if (static_cast<size_t>(job.shards) > episodes) {
    throw InputError(
        "--shards", "",
        std::to_string(job.shards) + " shards for " + std::to_string(episodes) + " episodes: some would be empty");
  }

  const fs::path slurm_dir = fs::path(job.out) / "slurm";
  fs::create_directories(slurm_dir);
  const fs::path array_script = slurm_dir / "shards.sbatch", merge_script = slurm_dir / "merge.sbatch";
  WriteScript(array_script, ShardArrayScript(job));
  WriteScript(merge_script, MergeScript(job));

  nlohmann::json summary = {{"suite", suite.name},
                            {"episodes", episodes},
                            {"shards", job.shards},
                            {"array_script", array_script.string()},
                            {"merge_script", merge_script.string()},
                            {"results", (fs::path(job.out) / "results.json").string()}};
  if (args.submit) {
    const std::string array_id = Sbatch(ShellQuote(array_script.string()));
    const std::string merge_id = Sbatch("--dependency=afterok:" + array_id + " " + ShellQuote(merge_script.string()));
    summary["array_job"] = array_id;
    summary["merge_job"] = merge_id;
  }
  if (args.json_output) {
    std::cout << summary.dump(2) << "\n";
    return;
  }
  std::cout << "wrote " << array_script.string() << " (" << job.shards << " shards of " << suite.name << ", "
            << episodes << " episodes) and " << merge_script.string() << "\n";
  if (args.submit) {
    std::cout << "submitted array job " << summary["array_job"].get<std::string>() << " and merge job "
              << summary["merge_job"].get<std::string>() << "; results in " << summary["results"].get<std::string>()
              << "\n";
  } else {
    std::cout << "submit with:\n  array=$(sbatch --parsable " << ShellQuote(array_script.string()) << ")\n"
              << "  sbatch --dependency=afterok:$array " << ShellQuote(merge_script.string()) << "\n";
  }
}

}  // namespace

void AddSlurmCommand(CLI::App& root) {
  auto args = std::make_shared<SlurmArgs>();
  CLI::App* slurm = root.add_subcommand(
      "slurm",
      "write (and with --submit submit) a Slurm job array running a suite as N shards, and a merge job "
      "that joins them once all have succeeded (docs/scale-out.md)");
  slurm->add_option("SUITE", args->suite, "suite file, or the name of a shipped suite (smoke → suites/smoke.json)")
      ->required();
  slurm->add_option("--shards", args->shards, "number of shards: one array task each (1 to 100000)")
      ->required()
      ->check(CLI::Range(1, 100000));
  slurm
      ->add_option("--cpus-per-shard", args->cpus_per_shard,
                   "CPUs of each task (--cpus-per-task), one worker thread each (default 1)")
      ->check(CLI::Range(1, 1024));
  slurm->add_option("--partition", args->partition, "Slurm partition (default: the cluster's)");
  slurm->add_option("--time", args->time_limit, "time limit per task, in Slurm's format (30, 1:00:00, 1-0)");
  slurm
      ->add_option("--out", args->out,
                   "output directory: shards/, slurm/ and the merged results (default: results/SUITE_NAME)")
      ->check(NonEmptyPath());
  slurm->add_flag("--submit", args->submit, "submit both jobs with sbatch (the merge with --dependency=afterok)");
  slurm->add_flag("--json", args->json_output, "print what was written (and the job ids) as JSON");
  slurm->callback([args] { SlurmCommand(*args); });
}

}  // namespace locobench::bench
