// A directory of its own for one test's files. CTest runs test cases as parallel processes, and several build trees
// may test on one machine: a fixed path (in the build tree or the system temp directory) is shared by all of them and
// races. mkdtemp's names are unique; the directories are removed when the test process exits.
#pragma once

#include <stdlib.h>

#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace locobench::testing {

namespace internal {
// Removes the directories made by UniqueTempDir at process exit (kept when LOCOBENCH_KEEP_TEST_FILES is set).
class TempDirs {
 public:
  ~TempDirs() {
    if (std::getenv("LOCOBENCH_KEEP_TEST_FILES")) return;
    std::error_code ignored;
    for (const auto& dir : dirs_) std::filesystem::remove_all(dir, ignored);
  }
  void Add(const std::filesystem::path& dir) {
    std::lock_guard<std::mutex> lock(mutex_);
    dirs_.push_back(dir);
  }

 private:
  std::mutex mutex_;
  std::vector<std::filesystem::path> dirs_;
};
inline TempDirs& Registry() {
  static TempDirs dirs;
  return dirs;
}
}  // namespace internal

// A new, empty directory named after `label` under the system temp directory.
inline std::filesystem::path UniqueTempDir(const std::string& label) {
  std::string pattern = (std::filesystem::temp_directory_path() / ("locobench-" + label + "-XXXXXX")).string();
  if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed for " + pattern);
  internal::Registry().Add(pattern);
  return pattern;
}

}  // namespace locobench::testing
