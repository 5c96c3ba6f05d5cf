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

// Slice of a [1, 3, 4] input (values 0..11, reshaped): whole contiguous rows at an offset on two axes, a strided last
// axis, and a reversed one, each against the element-wise definition.
TEST(OnnxWriter, SliceRowsStridesAndReversal) {
  struct Case {
    std::vector<std::int64_t> starts, ends, axes, steps;
    std::vector<float> expected;
  };
  const std::vector<Case> cases = {
      {{1, 1}, {3, 4}, {1, 2}, {1, 1}, {5, 6, 7, 9, 10, 11}},  // rows 1–2, columns 1–3: contiguous runs
      {{0}, {4}, {2}, {2}, {0, 2, 4, 6, 8, 10}},               // every second column
      {{-1}, {-5}, {2}, {-1}, {3, 2, 1, 0, 7, 6, 5, 4, 11, 10, 9, 8}},  // columns reversed
  };
  for (size_t c = 0; c < cases.size(); ++c) {
    OnnxGraphBuilder g("slice", 13);
    g.AddInput("obs", {1, 12});
    const auto n = static_cast<std::int64_t>(cases[c].starts.size());
    std::string x = g.AddNode("Reshape", "cube", {"obs", g.AddInitializerInt64("shape", {3}, {1, 3, 4})})[0];
    x = g.AddNode("Slice", "slice", {x, g.AddInitializerInt64("starts", {n}, cases[c].starts),
                                     g.AddInitializerInt64("ends", {n}, cases[c].ends),
                                     g.AddInitializerInt64("axes", {n}, cases[c].axes),
                                     g.AddInitializerInt64("steps", {n}, cases[c].steps)})[0];
    const auto size = static_cast<std::int64_t>(cases[c].expected.size());
    g.AddNode("Reshape", "flat", {x, g.AddInitializerInt64("flat", {2}, {1, size})}, 1, {}, {"y"});
    g.AddOutput("y", {1, size});
    OnnxSession session(OnnxModel::FromBytes(g.Serialize(), "slice"));
    std::vector<float> obs(12);
    for (int k = 0; k < 12; ++k) obs[static_cast<size_t>(k)] = static_cast<float>(k);
    EXPECT_EQ(session.Evaluate(obs), cases[c].expected) << "case " << c;
  }
}

// Gemm with a constant B (packed at load) and each form of C: the bias (N) is added inside the product; a scalar,
// a column (M, 1) and a full (M, N) C, and alpha/beta other than 1, take the general path after it.
TEST(OnnxWriter, GemmBiasForms) {
  struct Case {
    std::vector<std::int64_t> c_shape;
    std::vector<float> c;
    float alpha, beta;
  };
  const std::vector<float> b = {1, 2, 3, 4, 5, 6};  // B (3 × 2), row-major
  const std::vector<Case> cases = {{{2}, {0.5f, -1.0f}, 1.0f, 1.0f},
                                   {{}, {0.25f}, 1.0f, 1.0f},
                                   {{2, 1}, {1.0f, 2.0f}, 1.0f, 1.0f},
                                   {{2, 2}, {1.0f, 2.0f, 3.0f, 4.0f}, 2.0f, 0.5f},
                                   {{1, 2}, {0.5f, -1.0f}, 1.0f, 3.0f}};
  const std::vector<float> a = {1, 0, -1, 0.5f, 2, 1};  // A (2 × 3)
  for (size_t t = 0; t < cases.size(); ++t) {
    const Case& c = cases[t];
    OnnxGraphBuilder g("gemm", 13);
    g.AddInput("obs", {2, 3});
    g.AddNode("Gemm", "gemm", {"obs", g.AddInitializer("B", {3, 2}, b), g.AddInitializer("C", c.c_shape, c.c)}, 1,
              {{"alpha", c.alpha}, {"beta", c.beta}}, {"y"});
    g.AddOutput("y", {2, 2});
    OnnxSession session(OnnxModel::FromBytes(g.Serialize(), "gemm"));
    const std::vector<float> y = session.Evaluate(a);
    ASSERT_EQ(y.size(), 4u);
    for (int r = 0; r < 2; ++r) {
      for (int col = 0; col < 2; ++col) {
        float ab = 0.0f;
        for (int k = 0; k < 3; ++k) ab += a[static_cast<size_t>(r * 3 + k)] * b[static_cast<size_t>(k * 2 + col)];
        const size_t ci = c.c.size() == 1 ? 0 : c.c_shape.size() == 1 ? col : c.c_shape[0] == 1 ? col
                        : c.c_shape[1] == 1 ? r : r * 2 + col;
        EXPECT_NEAR(y[static_cast<size_t>(r * 2 + col)], c.alpha * ab + c.beta * c.c[ci], 1e-6)
            << "case " << t << " at (" << r << ", " << col << ")";
      }
    }
  }
}

TEST(OnnxWriter, SerialisationIsDeterministic) {
  EXPECT_EQ(MixGraph(17).Serialize(), MixGraph(17).Serialize());
}

// The InputError a graph raises at load; a failed expectation when it loads.
InputError LoadError(const OnnxGraphBuilder& g, const std::string& source) {
  try {
    OnnxModel::FromBytes(g.Serialize(), source);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << source << ": no error";
  return InputError(source, "", "(loaded)");
}

TEST(OnnxWriter, UnsupportedOperatorNamesTheNode) {
  OnnxGraphBuilder g("lstm", 17);
  g.AddInput("obs", {1, 4});
  g.AddNode("Softplus", "head/softplus", {"obs"}, 1, {}, {"y"});
  g.AddOutput("y", {1, 4});
  const InputError e = LoadError(g, "softplus.onnx");
  EXPECT_EQ(e.field(), "node 'head/softplus' (Softplus)");
  EXPECT_NE(std::string(e.what()).find("unsupported operator Softplus"), std::string::npos) << e.what();
}

TEST(OnnxWriter, ShapeErrorsSurfaceAtLoad) {
  OnnxGraphBuilder g("bad", 17);
  g.AddInput("obs", {1, 5});
  g.AddNode("Gemm", "layer0", {"obs", g.AddInitializer("W", {4, 3}, std::vector<float>(12, 0.0f))}, 1, {}, {"y"});
  g.AddOutput("y", {1, 3});
  const InputError e = LoadError(g, "bad.onnx");
  EXPECT_EQ(e.field(), "node 'layer0' (Gemm)");
  EXPECT_NE(std::string(e.what()).find("inner dimensions"), std::string::npos) << e.what();
}

TEST(OnnxWriter, NewerOpsetIsRefused) {
  OnnxGraphBuilder g("future", 30);
  g.AddInput("obs", {1, 2});
  g.AddNode("Relu", "r", {"obs"}, 1, {}, {"y"});
  g.AddOutput("y", {1, 2});
  const InputError e = LoadError(g, "future.onnx");
  EXPECT_EQ(e.field(), "opset_import");
}

}  // namespace
}  // namespace locobench::policies::neural
