// Robots the built-in controller tests run on: the project's Go1 and Ask1 (when their folders exist) and the corpus
// Go1 of example-robot-data (when ../shared is there). Missing ones are skipped, never silently passed.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "robots/robot_loader.h"

namespace locobench::policies::builtin::testing {

struct TestRobot {
  std::string label;
  std::string path;  // robot.json folder or URDF
  std::map<std::string, std::string> package_dirs;
};

// Readable test names and failure messages instead of a byte dump.
inline void PrintTo(const TestRobot& r, std::ostream* os) { *os << r.label; }

inline std::vector<TestRobot> CandidateRobots() {
  const std::string src = LOCOBENCH_SOURCE_DIR;
  const std::string shared = LOCOBENCH_SHARED_DIR;
  return {
      {"go1", src + "/robots/go1", {}},
      {"ask1", src + "/robots/ask1", {}},
      {"corpus_go1", shared + "/urdf-corpus/robots/go1_description/urdf/go1.urdf",
       {{"example-robot-data", shared + "/urdf-corpus"}}},
  };
}

inline std::optional<robots::RobotModel> LoadTestRobot(const TestRobot& r) {
  if (!std::filesystem::exists(r.path)) return std::nullopt;
  robots::LoadOptions options;
  options.package_dirs = r.package_dirs;
  options.load_visual_meshes = false;
  options.warn = [](const std::string&) {};
  return robots::LoadRobot(r.path, options);
}

}  // namespace locobench::policies::builtin::testing
