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

// A fresh folder of this test's own holding `policy` as policy.json; relative model paths are made absolute against
// `model_dir` so the package can point at a shipped ONNX file.
inline std::string WritePackage(const std::string& name, nlohmann::json policy, const std::string& model_dir) {
  const std::filesystem::path dir = locobench::testing::UniqueTempDir("policy-" + name);
  if (policy.contains("model") && policy["model"].contains("onnx")) {
    const std::filesystem::path onnx = policy["model"]["onnx"].get<std::string>();
    if (onnx.is_relative()) policy["model"]["onnx"] = (std::filesystem::path(model_dir) / onnx).string();
  }
  std::ofstream(dir / "policy.json") << policy.dump(2);
  return dir.string();
}

}  // namespace locobench::policies::neural::testing
