// The ONNX evaluator against references computed elsewhere: torch (the exporter's own framework) for the rsl_rl-style
// fixtures, an independent float64 numpy re-implementation for the MuJoCo Playground Go1 policy, and OpenCV dnn as a
// second C++ evaluator. Agreement required: 1e-5 on every output of 100 random inputs.
#include <gtest/gtest.h>
#include <onnx/onnx_pb.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "common/error.h"
#include "policies/neural/onnx_model.h"
#include "policies/neural/onnx_writer.h"
#include "policies/neural/opencv_onnx.h"

namespace locobench::policies::neural {
namespace {

constexpr double kTolerance = 1e-5;

std::string Scientific(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.3g", v);
  return buffer;
}

struct Reference {
  std::vector<std::vector<float>> inputs, outputs;
};

Reference ReadReference(const std::string& path) {
  std::ifstream file(path);
  EXPECT_TRUE(file.good()) << path;
  const nlohmann::json j = nlohmann::json::parse(file);
  Reference r;
  for (const auto& row : j.at("inputs")) r.inputs.push_back(row.get<std::vector<float>>());
  for (const auto& row : j.at("outputs")) r.outputs.push_back(row.get<std::vector<float>>());
  return r;
}

std::string Data(const std::string& name) { return std::string(LOCOBENCH_TEST_DATA_DIR) + "/" + name; }
std::string PlaygroundOnnx() {
  return std::string(LOCOBENCH_SHARED_DIR) + "/external-policies/playground-go1/go1_policy.onnx";
}

// Max |ours − reference| over all outputs of all samples.
double MaxError(const std::string& onnx_path, const Reference& ref) {
  OnnxSession session(OnnxModel::Load(onnx_path));
  double max_error = 0.0;
  for (size_t s = 0; s < ref.inputs.size(); ++s) {
    const std::vector<float>& out = session.Evaluate(ref.inputs[s]);
    EXPECT_EQ(out.size(), ref.outputs[s].size());
    for (size_t k = 0; k < out.size() && k < ref.outputs[s].size(); ++k) {
      max_error = std::max(max_error, std::abs(static_cast<double>(out[k]) - ref.outputs[s][k]));
    }
  }
  return max_error;
}

TEST(OnnxModel, TorchExportOpset11MatchesTorch) {
  const Reference ref = ReadReference(Data("rsl_mlp_opset11.ref.json"));
  ASSERT_EQ(ref.inputs.size(), 100u);
  const double err = MaxError(Data("rsl_mlp_opset11.onnx"), ref);
  RecordProperty("max_abs_error", Scientific(err));
  EXPECT_LT(err, kTolerance);
}

TEST(OnnxModel, TorchExportOpset17MatchesTorch) {
  const Reference ref = ReadReference(Data("rsl_mlp_opset17.ref.json"));
  ASSERT_EQ(ref.inputs.size(), 100u);
  const double err = MaxError(Data("rsl_mlp_opset17.onnx"), ref);
  RecordProperty("max_abs_error", Scientific(err));
  EXPECT_LT(err, kTolerance);
}

TEST(OnnxModel, OperatorMixMatchesTorch) {
  const Reference ref = ReadReference(Data("ops_mix_opset13.ref.json"));
  const double err = MaxError(Data("ops_mix_opset13.onnx"), ref);
  EXPECT_LT(err, kTolerance);
}

TEST(OnnxModel, PlaygroundGo1MatchesNumpy) {
  if (!std::filesystem::exists(PlaygroundOnnx())) GTEST_SKIP() << "no ../shared/ Playground policy";
  const Reference ref = ReadReference(Data("playground_go1.ref.json"));
  ASSERT_EQ(ref.inputs.size(), 100u);
  const double err = MaxError(PlaygroundOnnx(), ref);
  RecordProperty("max_abs_error", Scientific(err));
  EXPECT_LT(err, kTolerance);
}

TEST(OnnxModel, ShippedPlaygroundCopyMatchesNumpy) {
  const std::string path = std::string(LOCOBENCH_SOURCE_DIR) + "/policies/playground-go1/go1_policy.onnx";
  const Reference ref = ReadReference(Data("playground_go1.ref.json"));
  EXPECT_LT(MaxError(path, ref), kTolerance);
}

TEST(OnnxModel, DescribesThePlaygroundGraph) {
  if (!std::filesystem::exists(PlaygroundOnnx())) GTEST_SKIP() << "no ../shared/ Playground policy";
  const auto model = OnnxModel::Load(PlaygroundOnnx());
  ASSERT_EQ(model->inputs().size(), 1u);
  EXPECT_EQ(model->inputs()[0].name, "obs");
  EXPECT_EQ(model->inputs()[0].numel(), 48);
  ASSERT_EQ(model->outputs().size(), 1u);
  EXPECT_EQ(model->outputs()[0].name, "continuous_actions");
  EXPECT_EQ(model->output_shapes()[0], (std::vector<std::int64_t>{1, 12}));
  EXPECT_EQ(model->opset(), 11);
  EXPECT_EQ(model->operator_counts().at("Gemm"), 4);
  EXPECT_EQ(model->operator_counts().at("Split"), 1);
}

// OpenCV dnn and our evaluator agree with each other on the fixtures OpenCV 4.6 can import (the seed actor is checked
// in seed_actor_test.cc).
TEST(OnnxModel, AgreesWithOpenCvDnn) {
  std::vector<std::pair<std::string, std::string>> models = {
      {Data("rsl_mlp_opset11.onnx"), Data("rsl_mlp_opset11.ref.json")},
      {Data("rsl_mlp_opset17.onnx"), Data("rsl_mlp_opset17.ref.json")}};
  for (const auto& [onnx_path, ref_path] : models) {
    const Reference ref = ReadReference(ref_path);
    OnnxSession ours(OnnxModel::Load(onnx_path));
    OpenCvOnnxModel theirs(onnx_path);
    double max_error = 0.0;
    for (size_t s = 0; s < ref.inputs.size(); ++s) {
      const std::vector<float> a = ours.Evaluate(ref.inputs[s]);
      const std::vector<float> b = theirs.Evaluate(ref.inputs[s]);
      ASSERT_EQ(a.size(), b.size()) << onnx_path;
      for (size_t k = 0; k < a.size(); ++k) max_error = std::max(max_error, std::abs(double(a[k]) - b[k]));
    }
    RecordProperty("opencv_max_abs_difference_" + std::filesystem::path(onnx_path).stem().string(), Scientific(max_error));
    EXPECT_LT(max_error, kTolerance) << onnx_path;
  }
}

// Recorded in docs/policies.md: OpenCV 4.6 rejects the Playground policy (tf2onnx Gemm with a [K, N] weight and bias)
// and a torch-exported Div whose operands broadcast on a middle axis, both of which our evaluator runs. If this starts
// failing, OpenCV improved and the docs should say so.
TEST(OnnxModel, OpenCvDnnRejectsWhatWeRun) {
  EXPECT_THROW(OpenCvOnnxModel(Data("ops_mix_opset13.onnx")), InputError);
  const std::string shipped = std::string(LOCOBENCH_SOURCE_DIR) + "/policies/playground-go1/go1_policy.onnx";
  EXPECT_THROW(OpenCvOnnxModel{shipped}, InputError);
}

TEST(OnnxModel, CorruptFileIsAnInputError) {
  const std::string bytes = "\x08\x07\x12\x05pytorch garbage that is not a protobuf \xff\xff\xff";
  try {
    OnnxModel::FromBytes(bytes, "corrupt.onnx");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "corrupt.onnx");
    EXPECT_NE(std::string(e.what()).find("ONNX"), std::string::npos) << e.what();
  }
  EXPECT_THROW(OnnxModel::Load("/nonexistent/model.onnx"), InputError);
}

TEST(OnnxModel, TruncatedFileIsAnInputError) {
  std::ifstream file(Data("rsl_mlp_opset11.onnx"), std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 1000u);
  EXPECT_THROW(OnnxModel::FromBytes(bytes.substr(0, bytes.size() / 2), "truncated.onnx"), InputError);
}

TEST(OnnxModel, WrongInputSizeIsAnInputError) {
  OnnxSession session(OnnxModel::Load(Data("rsl_mlp_opset11.onnx")));
  const std::vector<float> too_short(44, 0.0f);
  try {
    session.Evaluate(too_short);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "input 'obs'");
    EXPECT_NE(std::string(e.what()).find("takes 45 values"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("got 44"), std::string::npos) << e.what();
  }
}

// Issue 16: input dims of 1e10 and negative initializer dims ended in bad_alloc or a wrapped product (exit 3); a
// reshape to 2^32 × 2^32 overflowed in Numel. Each is refused naming the tensor or the node, before allocating.
std::string LoadError(const std::string& bytes, const std::string& source) {
  try {
    OnnxModel::FromBytes(bytes, source);
  } catch (const InputError& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(OnnxModel, HugeOrNegativeDimsAreRefusedNamingTheTensor) {
  OnnxGraphBuilder huge_input("g", 17);
  huge_input.AddInput("obs", {1, 10000000000});
  huge_input.AddOutput("actions", {1, 10000000000});
  huge_input.AddNode("Relu", "relu", {"obs"}, 1, {}, {"actions"});
  EXPECT_EQ(LoadError(huge_input.Serialize(), "huge.onnx"),
            "huge.onnx: input 'obs': 'obs': shape [1, 10000000000] has a negative dim or more than 268435456 elements "
            "(the 1 GiB limit per tensor)");

  // The writer refuses a negative dim itself: written with a good one, then edited in the protobuf.
  OnnxGraphBuilder negative("g", 17);
  negative.AddInput("obs", {1, 3});
  negative.AddOutput("actions", {1, 3});
  const std::string bias = negative.AddInitializer("bias", {3}, {1.0f, 2.0f, 3.0f});
  negative.AddNode("Add", "add", {"obs", bias}, 1, {}, {"actions"});
  onnx::ModelProto proto;
  ASSERT_TRUE(proto.ParseFromString(negative.Serialize()));
  ASSERT_EQ(proto.graph().initializer_size(), 1);
  proto.mutable_graph()->mutable_initializer(0)->set_dims(0, -3);
  const std::string message = LoadError(proto.SerializeAsString(), "negative.onnx");
  EXPECT_EQ(message.rfind("negative.onnx: initializer 'bias': tensor 'bias': shape [-3] has a negative dim", 0), 0u)
      << message;

  OnnxGraphBuilder reshape("g", 17);
  reshape.AddInput("obs", {1, 2});
  reshape.AddOutput("actions", {1, 2});
  const std::string shape = reshape.AddInitializerInt64("shape", {2}, {4294967296, 4294967296});
  reshape.AddNode("Reshape", "reshape", {"obs", shape}, 1, {}, {"actions"});
  const std::string reshaped = LoadError(reshape.Serialize(), "reshape.onnx");
  EXPECT_EQ(
      reshaped.rfind("reshape.onnx: node 'reshape' (Reshape): shape [4294967296, 4294967296] has a negative dim or "
                     "more than 268435456 elements",
                     0),
      0u)
      << reshaped;
}

TEST(OnnxModel, SessionsOfOneModelAreIndependent) {
  const auto model = OnnxModel::Load(Data("rsl_mlp_opset17.onnx"));
  const Reference ref = ReadReference(Data("rsl_mlp_opset17.ref.json"));
  OnnxSession a(model), b(model);
  const std::vector<float> first = a.Evaluate(ref.inputs[0]);
  b.Evaluate(ref.inputs[1]);
  EXPECT_EQ(a.Evaluate(ref.inputs[0]), first);
}

}  // namespace
}  // namespace locobench::policies::neural
