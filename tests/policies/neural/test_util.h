// Helpers shared by the neural-policy tests: temporary policy packages written from JSON.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "tests/temp_dir.h"

namespace locobench::policies::neural::testing {

inline std::string SourceDir() { return LOCOBENCH_SOURCE_DIR; }
inline std::string PlaygroundDir() { return SourceDir() + "/policies/playground-go1"; }
inline std::string SeedDir() { return SourceDir() + "/policies/ask1-seed-init"; }

inline nlohmann::json ReadJson(const std::string& path) {
  std::ifstream file(path);
  return nlohmann::json::parse(file);
}

// A fresh folder of this test's own holding `policy` as policy.json and, for a relative model path, a copy of that
// file from `model_dir` (a shipped ONNX file): a package reads its files only from inside its folder.
inline std::string WritePackage(const std::string& name, nlohmann::json policy, const std::string& model_dir) {
  const std::filesystem::path dir = locobench::testing::UniqueTempDir("policy-" + name);
  if (policy.contains("model") && policy["model"].contains("onnx")) {
    const std::filesystem::path onnx = policy["model"]["onnx"].get<std::string>();
    const std::filesystem::path source = std::filesystem::path(model_dir) / onnx;
    if (onnx.is_relative() && std::filesystem::exists(source)) {
      std::filesystem::copy_file(source, dir / onnx.filename());
      policy["model"]["onnx"] = onnx.filename().string();
    }
  }
  std::ofstream(dir / "policy.json") << policy.dump(2);
  return dir.string();
}

}  // namespace locobench::policies::neural::testing
