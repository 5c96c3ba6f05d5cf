// OnnxGraphBuilder: graphs it writes load back and evaluate as built, at opset 13 and 18 (Split with num_outputs);
// serialisation is deterministic; an unsupported operator is an error naming the node.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "policies/neural/onnx_model.h"
#include "policies/neural/onnx_writer.h"

namespace locobench::policies::neural {
namespace {

// obs [1, 6] → MatMul by W (6 × 4) → Relu → Split into two [1, 2] → Concat(b, a) → Reshape [2, 2] → Flatten → Clip
// → Mul by 2 → Sub 1 → Div by 4 → Sigmoid/Tanh heads concatenated: exercises the evaluator's operators in one graph.
OnnxGraphBuilder MixGraph(int opset) {
  OnnxGraphBuilder g("mix", opset);
  g.AddInput("obs", {1, 6});
  std::vector<float> w(24);
  for (int k = 0; k < 24; ++k) w[static_cast<size_t>(k)] = 0.1f * static_cast<float>(k % 7) - 0.25f;
  const std::string W = g.AddInitializer("W", {6, 4}, w);
  std::string x = g.AddNode("MatMul", "mm", {"obs", W})[0];
  x = g.AddNode("Relu", "relu", {x})[0];
  std::vector<std::string> parts;
  if (opset >= 18) {
    parts = g.AddNode("Split", "split", {x}, 2, {{"axis", std::int64_t{1}}, {"num_outputs", std::int64_t{2}}});
  } else {
    parts = g.AddNode("Split", "split", {x, g.AddInitializerInt64("sizes", {2}, {2, 2})}, 2, {{"axis", std::int64_t{1}}});
  }
  x = g.AddNode("Concat", "cat", {parts[1], parts[0]}, 1, {{"axis", std::int64_t{1}}})[0];
  x = g.AddNode("Reshape", "reshape", {x, g.AddInitializerInt64("shape", {2}, {2, 2})})[0];
  x = g.AddNode("Flatten", "flatten", {x}, 1, {{"axis", std::int64_t{0}}})[0];  // [1, 4]
  x = g.AddNode("Clip", "clip", {x, g.AddInitializer("lo", {}, {0.05f}), g.AddInitializer("hi", {}, {0.6f})})[0];
  x = g.AddNode("Mul", "mul", {x, g.AddInitializer("two", {1}, {2.0f})})[0];
  x = g.AddNode("Sub", "sub", {x, g.AddInitializer("one", {}, {1.0f})})[0];
  x = g.AddNode("Div", "div", {x, g.AddInitializer("four", {1, 4}, {4.0f, 4.0f, 4.0f, 4.0f})})[0];
  const std::string s = g.AddNode("Sigmoid", "sig", {x})[0];
  const std::string t = g.AddNode("Tanh", "tanh", {x})[0];
  const std::string y = g.AddNode("Concat", "heads", {s, t}, 1, {{"axis", std::int64_t{-1}}})[0];
  g.AddNode("Identity", "out", {y}, 1, {}, {"y"});
  g.AddOutput("y", {1, 8});
  return g;
}

std::vector<float> MixReference(const std::vector<float>& obs) {
  std::vector<float> h(4, 0.0f);
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 6; ++r) h[c] += obs[r] * (0.1f * static_cast<float>((r * 4 + c) % 7) - 0.25f);
    h[c] = std::max(h[c], 0.0f);
  }
  const std::vector<float> swapped = {h[2], h[3], h[0], h[1]};
  std::vector<float> y(8);
  for (int k = 0; k < 4; ++k) {
    const float v = (2.0f * std::clamp(swapped[k], 0.05f, 0.6f) - 1.0f) / 4.0f;
    y[k] = 1.0f / (1.0f + std::exp(-v));
    y[4 + k] = std::tanh(v);
  }
  return y;
}

TEST(OnnxWriter, GraphsEvaluateAsBuilt) {
  for (int opset : {13, 17, 18}) {
    const auto model = OnnxModel::FromBytes(MixGraph(opset).Serialize(), "mix");
    EXPECT_EQ(model->opset(), opset);
    OnnxSession session(model);
    for (int trial = 0; trial < 5; ++trial) {
      std::vector<float> obs(6);
      for (int k = 0; k < 6; ++k) obs[k] = 0.3f * static_cast<float>((k * (trial + 3)) % 5) - 0.4f;
      const std::vector<float> y = session.Evaluate(obs);
      const std::vector<float> ref = MixReference(obs);
      ASSERT_EQ(y.size(), 8u);
      for (int k = 0; k < 8; ++k) EXPECT_NEAR(y[k], ref[k], 1e-6) << "opset " << opset << " output " << k;
    }
  }
}

TEST(OnnxWriter, SerialisationIsDeterministic) {
  EXPECT_EQ(MixGraph(17).Serialize(), MixGraph(17).Serialize());
}

TEST(OnnxWriter, UnsupportedOperatorNamesTheNode) {
  OnnxGraphBuilder g("lstm", 17);
  g.AddInput("obs", {1, 4});
  g.AddNode("Softplus", "head/softplus", {"obs"}, 1, {}, {"y"});
  g.AddOutput("y", {1, 4});
  try {
    OnnxModel::FromBytes(g.Serialize(), "softplus.onnx");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "node 'head/softplus' (Softplus)");
    EXPECT_NE(std::string(e.what()).find("unsupported operator Softplus"), std::string::npos) << e.what();
  }
}

TEST(OnnxWriter, ShapeErrorsSurfaceAtLoad) {
  OnnxGraphBuilder g("bad", 17);
  g.AddInput("obs", {1, 5});
  g.AddNode("Gemm", "layer0", {"obs", g.AddInitializer("W", {4, 3}, std::vector<float>(12, 0.0f))}, 1, {}, {"y"});
  g.AddOutput("y", {1, 3});
  try {
    OnnxModel::FromBytes(g.Serialize(), "bad.onnx");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "node 'layer0' (Gemm)");
    EXPECT_NE(std::string(e.what()).find("inner dimensions"), std::string::npos) << e.what();
  }
}

TEST(OnnxWriter, NewerOpsetIsRefused) {
  OnnxGraphBuilder g("future", 30);
  g.AddInput("obs", {1, 2});
  g.AddNode("Relu", "r", {"obs"}, 1, {}, {"y"});
  g.AddOutput("y", {1, 2});
  try {
    OnnxModel::FromBytes(g.Serialize(), "future.onnx");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "opset_import");
  }
}

}  // namespace
}  // namespace locobench::policies::neural
