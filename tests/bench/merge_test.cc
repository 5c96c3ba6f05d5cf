// Shards and merge end to end through the locobench command line: a suite run as shards and merged equals the same
// suite run in one process (episodes byte for byte, aggregates, thresholds, files); mixtures, overlaps and gaps are
// refused with exit 2 naming what is wrong; a shard killed mid-run resumes from its journal.
#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>
#include "reports/results_dir.h"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "../reports/json_schema_subset.h"
#include "results_text.h"
#include "shell.h"
#include "small_suite.h"
#include "tests/temp_dir.h"

namespace locobench::bench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::Locobench;
using testing::RawSection;
using testing::ReadText;
using testing::ShellResult;

fs::path WriteSuite(const fs::path& dir, const json& doc) {
  const fs::path path = dir / (doc["name"].get<std::string>() + ".json");
  std::ofstream(path) << doc.dump(2);
  return path;
}

ShellResult RunSuite(const fs::path& suite, const fs::path& out, const std::string& extra = "") {
  return Locobench("run " + suite.string() + " --out " + out.string() + " --jobs 2 --quiet " + extra);
}

TEST(MergeTest, MergedShardsEqualTheUnshardedRun) {
  const fs::path dir = locobench::testing::UniqueTempDir("merge-equal");
  const fs::path suite = WriteSuite(dir, testing::SmallSuite());
  ASSERT_EQ(RunSuite(suite, dir / "plain").exit_code, 0);
  for (int i = 1; i <= 3; ++i) {
    const ShellResult r = RunSuite(suite, dir / ("shard" + std::to_string(i)), "--shard " + std::to_string(i) + "/3");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("small shard " + std::to_string(i) + "/3: "), std::string::npos) << r.output;
  }
  // Given in any order.
  const ShellResult merge = Locobench("merge " + (dir / "shard3").string() + " " + (dir / "shard1").string() + " " +
                                      (dir / "shard2").string() + " --out " + (dir / "merged").string());
  ASSERT_EQ(merge.exit_code, 0) << merge.output;
  EXPECT_NE(merge.output.find("small: merged 3 shards, 12 episodes"), std::string::npos) << merge.output;

  const fs::path plain = dir / "plain" / "results.json", merged = dir / "merged" / "results.json";
  ASSERT_NE(RawSection(plain, "episodes", "aggregates").find("\"id\""), std::string::npos);
  EXPECT_EQ(RawSection(merged, "episodes", "aggregates"), RawSection(plain, "episodes", "aggregates"));
  EXPECT_EQ(RawSection(merged, "aggregates", ""), RawSection(plain, "aggregates", ""));  // and thresholds
  // summary.md: the same tables under a header that names the run.
  const std::string summary_plain = ReadText(dir / "plain" / "summary.md");
  const std::string summary_merged = ReadText(dir / "merged" / "summary.md");
  const std::string table = "| robot";
  ASSERT_NE(summary_plain.find(table), std::string::npos);
  EXPECT_EQ(summary_merged.substr(summary_merged.find(table)), summary_plain.substr(summary_plain.find(table)));
  // Every trace and plot the unsharded run has (the per-episode ones copied, the sweep plot redrawn).
  for (const auto& entry : fs::recursive_directory_iterator(dir / "plain")) {
    if (!entry.is_regular_file()) continue;
    const fs::path relative = fs::relative(entry.path(), dir / "plain");
    if (relative == "journal.jsonl") continue;
    EXPECT_TRUE(fs::exists(dir / "merged" / relative)) << relative;
  }
  const std::string trace = reports::TraceRelativePath("go1/builtin:trot/flat@0/forward/seed3");
  EXPECT_EQ(ReadText(dir / "merged" / trace), ReadText(dir / "plain" / trace));

  // Each shard says what it is; the merged context lists the shards and is no shard itself.
  std::ifstream schema_file(std::string(LOCOBENCH_SOURCE_DIR) + "/docs/results-schema.json");
  reports::testing::SchemaSubsetValidator validator(json::parse(schema_file));
  size_t episodes = 0;
  for (int i = 1; i <= 3; ++i) {
    const json shard = json::parse(ReadText(dir / ("shard" + std::to_string(i)) / "results.json"));
    EXPECT_EQ(shard["context"]["shard"]["index"], i);
    EXPECT_EQ(shard["context"]["shard"]["count"], 3);
    EXPECT_EQ(shard["context"]["shard"]["suite_episodes"], 12);
    EXPECT_EQ(shard["context"]["shard"]["positions"].size(), shard["episodes"].size());
    episodes += shard["episodes"].size();
    const auto errors = validator.Validate(shard);
    EXPECT_TRUE(errors.empty()) << errors.front();
  }
  EXPECT_EQ(episodes, 12u);
  const json m = json::parse(ReadText(merged));
  EXPECT_FALSE(m["context"].contains("shard"));
  ASSERT_EQ(m["context"]["merged_from"].size(), 3u);
  EXPECT_EQ(m["context"]["merged_from"][2]["index"], 3);
  EXPECT_EQ(m["context"]["jobs"], 6);  // 2 workers in each of 3 shards
  const auto errors = validator.Validate(m);
  EXPECT_TRUE(errors.empty()) << errors.front();
}

// An error of `locobench merge`: exit 2 and the message on stderr.
void ExpectRefused(const std::string& args, const std::string& message) {
  const ShellResult r = Locobench("merge " + args);
  EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
  EXPECT_NE(r.output.find(message), std::string::npos) << args << "\n" << r.output;
}

TEST(MergeTest, RefusesOtherSuitesBuildsSplitsOverlapsAndGaps) {
  const fs::path dir = locobench::testing::UniqueTempDir("merge-refuse");
  json doc = testing::SmallSuite();
  doc["terrains"] = {{{"type", "flat"}}};
  doc["episode_length_s"] = 0.5;
  doc["traces"] = "none";
  const fs::path suite = WriteSuite(dir, doc);
  doc["seeds"] = {3, 5};
  doc["name"] = "other";
  const fs::path other = WriteSuite(dir, doc);
  const std::string a1 = (dir / "a1").string(), a2 = (dir / "a2").string(), b2 = (dir / "b2").string(),
                    c1 = (dir / "c1").string(), plain = (dir / "plain").string(),
                    out = " --out " + (dir / "m").string();
  ASSERT_EQ(RunSuite(suite, a1, "--shard 1/2").exit_code, 0);
  ASSERT_EQ(RunSuite(suite, a2, "--shard 2/2").exit_code, 0);
  ASSERT_EQ(RunSuite(other, b2, "--shard 2/2").exit_code, 0);
  ASSERT_EQ(RunSuite(suite, c1, "--shard 1/3").exit_code, 0);
  ASSERT_EQ(RunSuite(suite, plain).exit_code, 0);
  ASSERT_EQ(Locobench("merge " + a1 + " " + a2 + out).exit_code, 0);

  ExpectRefused(a1 + " " + b2 + out, b2 + "/results.json: context.shard.suite_hash: is of another suite than " + a1);
  ExpectRefused(a1 + " " + a2 + " " + a1 + out,
                a1 + ": context.shard.index: overlaps " + a1 + ": both are shard 1 of 2");
  ExpectRefused(a1 + out, "merge: missing shard(s) 2 of 2: 2 of the suite's 4 episodes are in none");
  ExpectRefused(a1 + " " + c1 + out, c1 + "/results.json: context.shard.count: is shard 1 of 3, " + a1 + " is of 2");
  ExpectRefused(plain + " " + a2 + out, plain + "/results.json: context.shard: missing: not a shard");
  ExpectRefused(a1 + " " + a2 + " --out " + a1, "--out: " + a1 + " is shard 1's own directory");

  // The same shard from another build: another commit in its context.
  json results = json::parse(ReadText(dir / "a2" / "results.json"));
  results["context"]["git_commit"] = "0123456789abcdef0123456789abcdef01234567";
  fs::create_directories(dir / "a2x");
  std::ofstream(dir / "a2x" / "results.json") << results.dump(2);
  ExpectRefused(a1 + " " + (dir / "a2x").string() + out,
                "/results.json: context.git_commit: '0123456789abcdef0123456789abcdef01234567' differs from " + a1);
}

// The journal's complete episode lines (after its header; a line being written does not parse yet).
size_t JournalEpisodes(const fs::path& dir) {
  std::ifstream in(dir / "journal.jsonl");
  std::string line;
  size_t n = 0;
  while (std::getline(in, line)) {
    const json row = json::parse(line, nullptr, false);
    n += !row.is_discarded() && row.contains("id");
  }
  return n;
}

TEST(MergeTest, AKilledShardResumesFromItsJournal) {
  const fs::path dir = locobench::testing::UniqueTempDir("merge-killed");
  json doc = testing::SmallSuite();
  doc["seeds"] = {3, 4, 5, 6};  // 24 episodes: time enough to kill a shard in the middle
  doc["traces"] = "none";
  const fs::path suite = WriteSuite(dir, doc);
  ASSERT_EQ(RunSuite(suite, dir / "plain").exit_code, 0);
  ASSERT_EQ(RunSuite(suite, dir / "s1", "--shard 1/2").exit_code, 0);

  // Shard 2 on one worker, killed (SIGKILL: nothing gets to clean up) once its journal holds two episodes.
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execl(LOCOBENCH_CLI, LOCOBENCH_CLI, "run", suite.c_str(), "--out", (dir / "s2").c_str(), "--shard", "2/2", "--jobs",
          "1", "--quiet", static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (JournalEpisodes(dir / "s2") < 2 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "shard 2 finished before it could be killed";
  const size_t kept = JournalEpisodes(dir / "s2");
  ASSERT_GE(kept, 2u);
  ASSERT_FALSE(fs::exists(dir / "s2" / "results.json"));

  const std::string shards =
      (dir / "s1").string() + " " + (dir / "s2").string() + " --out " + (dir / "merged").string();
  ExpectRefused(shards, (dir / "s2").string() +
                            ": has no results.json: the shard has not finished (its "
                            "journal holds " +
                            std::to_string(kept) + " episodes)");
  // Resumed (as a requeued Slurm task is): only the episodes the journal lacks run.
  const ShellResult resumed = RunSuite(suite, dir / "s2", "--shard 2/2 --resume --json");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  const json line = json::parse(resumed.output.substr(resumed.output.find('{')));
  EXPECT_EQ(line["ran"].get<size_t>() + kept, line["episodes"].get<size_t>());
  ASSERT_EQ(Locobench("merge " + shards).exit_code, 0);
  const std::string plain = RawSection(dir / "plain" / "results.json", "episodes", "aggregates");
  ASSERT_NE(plain.find("\"id\""), std::string::npos);
  EXPECT_EQ(RawSection(dir / "merged" / "results.json", "episodes", "aggregates"), plain);
}

}  // namespace
}  // namespace locobench::bench
