// OpenCV dnn as a second ONNX evaluator: kept to cross-check our own evaluator (tests) and to measure the choice
// between the two (benchmarks/onnx_benchmark.cc, docs/policies.md). Policies use OnnxModel/OnnxSession.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace locobench::policies::neural {

class OpenCvOnnxModel {
 public:
  // Throws InputError(path, "", ...) when OpenCV cannot import the model.
  explicit OpenCvOnnxModel(const std::string& path);
  ~OpenCvOnnxModel();
  OpenCvOnnxModel(const OpenCvOnnxModel&) = delete;
  OpenCvOnnxModel& operator=(const OpenCvOnnxModel&) = delete;

  // One [1, N] float32 input → the named output (empty: the first unconnected output), flattened.
  std::vector<float> Evaluate(const std::vector<float>& input, const std::string& output_name = "");

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace locobench::policies::neural
