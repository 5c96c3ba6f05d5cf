#include "common/data_root.h"

#include <cstdlib>
#include <filesystem>
#include <iostream>

#ifndef LOCOBENCH_SOURCE_DIR
#define LOCOBENCH_SOURCE_DIR "."
#endif

namespace locobench {
namespace {

namespace fs = std::filesystem;

bool HoldsData(const fs::path& dir) {
  std::error_code error;
  for (const char* folder : {"robots", "policies", "suites"}) {
    if (!fs::is_directory(dir / folder, error)) return false;
  }
  return true;
}

std::string ExecutablePath() {
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  return error ? std::string() : self.string();
}

}  // namespace

DataRootChoice DataRootBeside(const std::string& executable, const std::string& build_tree) {
  if (!executable.empty()) {
    const fs::path bin = fs::path(executable).parent_path();
    fs::path dir = bin;
    for (int up = 0; up <= 4 && !dir.empty(); ++up, dir = dir.parent_path()) {
      if (HoldsData(dir)) return {dir.string(), "beside the binary"};
      if (dir == dir.parent_path()) break;
    }
    const fs::path share = bin.parent_path() / "share" / "locobench";
    if (HoldsData(share)) return {share.string(), "install prefix"};
  }
  return {build_tree, "build tree"};
}

const DataRootChoice& FindDataRoot() {
  static const DataRootChoice choice = [] {
    if (const char* home = std::getenv("LOCOBENCH_HOME"); home != nullptr && *home != '\0') {
      return DataRootChoice{home, "LOCOBENCH_HOME"};
    }
    const std::string executable = ExecutablePath();
    DataRootChoice found = DataRootBeside(executable, LOCOBENCH_SOURCE_DIR);
    if (found.rule == "build tree") {
      std::cerr << "warning: no robots/, policies/ and suites/ beside "
                << (executable.empty() ? "this binary" : executable)
                << " or in its install prefix: reading those of the tree it was built in, " << found.path
                << " (set LOCOBENCH_HOME to choose; docs/commands.md \"Data root\")\n";
    }
    return found;
  }();
  return choice;
}

}  // namespace locobench
