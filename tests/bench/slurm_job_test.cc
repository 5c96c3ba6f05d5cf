// The sbatch scripts `locobench slurm` writes: their directives, and what their command lines expand to in a task.
#include "bench/slurm_job.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <vector>

#include "shell.h"
#include "tests/temp_dir.h"

namespace locobench::bench {
namespace {

namespace fs = std::filesystem;
using testing::Shell;

SlurmJob Job(const fs::path& dir) {
  SlurmJob job;
  job.locobench = "/bin/echo";  // the tasks' command lines are printed instead of run
  job.suite = "/data/suites/night's.json";
  job.suite_name = "nightly";
  job.out = (dir / "out").string();
  job.shards = 3;
  job.cpus_per_shard = 2;
  return job;
}

fs::path Write(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

TEST(SlurmJobTest, ArrayScriptHasOneTaskPerShardAndResumesOnRequeue) {
  const fs::path dir = locobench::testing::UniqueTempDir("slurm-job");
  SlurmJob job = Job(dir);
  std::string script = ShardArrayScript(job);
  for (const std::string& line :
       std::vector<std::string>{"#!/bin/bash\n", "#SBATCH --array=1-3\n", "#SBATCH --cpus-per-task=2\n",
                                "#SBATCH --ntasks=1\n", "#SBATCH --requeue\n", "#SBATCH --open-mode=append\n",
                                "#SBATCH --output=" + job.out + "/slurm/shard-%a.log\n"}) {
    EXPECT_NE(script.find(line), std::string::npos) << line << "\n" << script;
  }
  EXPECT_EQ(script.find("--partition"), std::string::npos);
  EXPECT_EQ(script.find("--time"), std::string::npos);
  job.partition = "cpu";
  job.time_limit = "1:00:00";
  script = ShardArrayScript(job);
  EXPECT_NE(script.find("#SBATCH --partition=cpu\n"), std::string::npos);
  EXPECT_NE(script.find("#SBATCH --time=1:00:00\n"), std::string::npos);

  // What task 2 runs, with Slurm's variables set (the quote in the suite's name survives the shell).
  const auto r = Shell("cd " + dir.string() + " && SLURM_ARRAY_TASK_ID=2 SLURM_CPUS_PER_TASK=2 bash " +
                       Write(dir / "shards.sbatch", script).string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output, "run /data/suites/night's.json --shard 2/3 --out " + job.out +
                          "/shards/2-of-3 --jobs 2 --resume --quiet --json\n");
}

TEST(SlurmJobTest, MergeScriptNamesEveryShardAndDiesWithAFailedArray) {
  const fs::path dir = locobench::testing::UniqueTempDir("slurm-merge");
  const SlurmJob job = Job(dir);
  const std::string script = MergeScript(job);
  EXPECT_NE(script.find("#SBATCH --kill-on-invalid-dep=yes\n"), std::string::npos) << script;
  EXPECT_NE(script.find("#SBATCH --output=" + job.out + "/slurm/merge.log\n"), std::string::npos) << script;
  const auto r = Shell("bash " + Write(dir / "merge.sbatch", script).string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output, "merge " + ShardDirectory(job, 1) + " " + ShardDirectory(job, 2) + " " + ShardDirectory(job, 3) +
                          " --out " + job.out + "\n");
  EXPECT_EQ(ShardDirectory(job, 2), job.out + "/shards/2-of-3");
}

TEST(SlurmJobTest, ShellQuoteMakesOneWord) {
  EXPECT_EQ(ShellQuote("plain"), "'plain'");
  EXPECT_EQ(ShellQuote("it's a $HOME"), "'it'\\''s a $HOME'");
  EXPECT_EQ(Shell("printf '%s|' " + ShellQuote("it's a $HOME")).output, "it's a $HOME|");
}

}  // namespace
}  // namespace locobench::bench
