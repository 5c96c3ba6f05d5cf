// Paths of the shared fixtures for robots/ tests (../shared/ beside the checkout; CI has it there).
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace locobench::testing {

inline std::string SharedDir() { return LOCOBENCH_SHARED_DIR; }
inline bool HaveSharedCorpus() { return std::filesystem::exists(SharedDir() + "/urdf-corpus/robots"); }

struct CorpusRobot {
  std::string name;
  std::string urdf;  // path relative to urdf-corpus/
};

inline std::vector<CorpusRobot> CorpusRobots() {
  return {{"go1", "robots/go1_description/urdf/go1.urdf"},
          {"a1", "robots/a1_description/urdf/a1.urdf"},
          {"go2", "robots/go2_description/urdf/go2.urdf"},
          {"anymal_c", "robots/anymal_c_simple_description/urdf/anymal.urdf"}};
}

inline std::map<std::string, std::string> CorpusPackages() {
  return {{"example-robot-data", SharedDir() + "/urdf-corpus"}};
}

}  // namespace locobench::testing
