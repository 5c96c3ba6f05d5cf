// The data root's rule (common/data_root.h) for binaries in a build folder, a copied tree, an install prefix and
// alone; and, through the real command, that a copied tree reads its own data and a lone binary says whose it reads.
#include "common/data_root.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/bench/shell.h"
#include "tests/temp_dir.h"

namespace locobench {
namespace {

namespace fs = std::filesystem;

void MakeDataTree(const fs::path& root) {
  for (const char* folder : {"robots", "policies", "suites"}) fs::create_directories(root / folder);
}

TEST(DataRoot, TheNearestTreeAboveTheBinaryThenTheInstallPrefixThenTheBuildTree) {
  const fs::path dir = testing::UniqueTempDir("data-root");
  MakeDataTree(dir / "tree");
  fs::create_directories(dir / "tree" / "build" / "bench");
  EXPECT_EQ(DataRootBeside((dir / "tree/build/bench/locobench").string(), "/src").path, (dir / "tree").string());
  EXPECT_EQ(DataRootBeside((dir / "tree/build/bench/locobench").string(), "/src").rule, "beside the binary");
  // A tree in the binary's own folder comes first.
  MakeDataTree(dir / "tree/build/bench");
  EXPECT_EQ(DataRootBeside((dir / "tree/build/bench/locobench").string(), "/src").path,
            (dir / "tree/build/bench").string());

  MakeDataTree(dir / "prefix/share/locobench");
  fs::create_directories(dir / "prefix/bin");
  const DataRootChoice installed = DataRootBeside((dir / "prefix/bin/locobench").string(), "/src");
  EXPECT_EQ(installed.path, (dir / "prefix/share/locobench").string());
  EXPECT_EQ(installed.rule, "install prefix");

  // Only part of a tree is not one; nothing found: the build tree.
  fs::create_directories(dir / "alone/robots");
  const DataRootChoice alone = DataRootBeside((dir / "alone/locobench").string(), "/src");
  EXPECT_EQ(alone.path, "/src");
  EXPECT_EQ(alone.rule, "build tree");
}

using bench::testing::Shell;
using bench::testing::ShellResult;

nlohmann::json JsonOf(const std::string& output) { return nlohmann::json::parse(output.substr(output.find('{'))); }

TEST(DataRoot, ACopiedTreeReadsItsOwnPoliciesAndALoneBinaryNamesTheTreeItReads) {
  const fs::path dir = testing::UniqueTempDir("data-root-copy");
  const fs::path source = LOCOBENCH_SOURCE_DIR;
  // A copied tree with one robot, one package and one suite, its binary in build/.
  const fs::path tree = dir / "copy";
  MakeDataTree(tree);
  fs::copy(source / "robots/go1", tree / "robots/go1", fs::copy_options::recursive);
  fs::copy(source / "policies/go1-seed", tree / "policies/go1-seed", fs::copy_options::recursive);
  fs::copy(source / "suites/smoke.json", tree / "suites/smoke.json");
  fs::create_directories(tree / "build");
  fs::copy(LOCOBENCH_CLI, tree / "build/locobench");
  ShellResult r = Shell("env -u LOCOBENCH_HOME " + (tree / "build/locobench").string() + " list policies --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
  nlohmann::json listed = JsonOf(r.output);
  EXPECT_EQ(listed["data_root"], tree.string());
  EXPECT_EQ(listed["data_root_rule"], "beside the binary");
  // The built-in controllers, and the copy's one package, not the source tree's dozen.
  std::vector<std::string> packages;
  for (const nlohmann::json& p : listed["policies"]) {
    if (p["kind"] == "onnx") packages.push_back(p["name"]);
  }
  EXPECT_EQ(packages, std::vector<std::string>{"go1-seed"}) << listed.dump();

  // The binary alone, away from any tree: it reads the tree it was built in, and says so.
  fs::create_directories(dir / "alone");
  fs::copy(LOCOBENCH_CLI, dir / "alone/locobench");
  r = Shell("env -u LOCOBENCH_HOME " + (dir / "alone/locobench").string() + " list suites --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: no robots/, policies/ and suites/ beside " + (dir / "alone/locobench").string()),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("reading those of the tree it was built in, " + source.string()), std::string::npos);
  EXPECT_EQ(JsonOf(r.output)["data_root_rule"], "build tree");

  // LOCOBENCH_HOME wins over both.
  r = Shell("LOCOBENCH_HOME=" + tree.string() + " " + (dir / "alone/locobench").string() + " list robots --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
  EXPECT_EQ(JsonOf(r.output)["data_root"], tree.string());
}

}  // namespace
}  // namespace locobench
