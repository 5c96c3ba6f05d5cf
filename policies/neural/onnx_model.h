// ONNX models of MLP policies, evaluated by our own float32 Eigen evaluator (docs/policies.md says why not OpenCV dnn).
//
// Model/Data split: OnnxModel is what is loaded (graph, weights, constant-folded values); it is immutable and shared
// between threads. OnnxSession holds one user's buffers (every intermediate tensor) and is what Run() writes into:
// one session per policy instance, never shared between threads.
//
// Supported: the default ONNX domain, opset 7–21 (tested 11–18), float32 data with int64 shape tensors, and the operators
// of MLP policies: Gemm, MatMul, Add, Sub, Mul, Div, Elu, Relu, Tanh, Sigmoid, Split, Concat, Slice, Identity, Clip,
// Reshape, Flatten, Constant. Anything else is an InputError naming the node and the operator.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "policies/neural/packed_matrix.h"

namespace locobench::policies::neural {

// A dense row-major tensor: float32 values or int64 values (shapes, indices), never both.
struct Tensor {
  enum class Type { kFloat, kInt64 };
  Type type = Type::kFloat;
  std::vector<std::int64_t> shape;
  std::vector<float> f;         // kFloat
  std::vector<std::int64_t> i;  // kInt64

  std::int64_t numel() const;
};

// A graph input or output as declared: dims < 0 are symbolic (batch) dims, taken as 1 when the model is checked.
struct TensorInfo {
  std::string name;
  std::vector<std::int64_t> shape;
  std::int64_t numel() const;  // product of the dims, symbolic dims counted as 1
};

class OnnxModel {
 public:
  // Parses, checks and constant-folds a model. Bad input (unreadable or corrupt file, unsupported operator, opset or
  // data type, inconsistent shapes found by a trial run on zeros) throws InputError(path, "node 'NAME' (OP)", ...).
  static std::shared_ptr<const OnnxModel> Load(const std::string& path);
  // The same from the serialised bytes; source names the model in errors.
  static std::shared_ptr<const OnnxModel> FromBytes(const std::string& bytes, const std::string& source);

  const std::string& source() const { return source_; }
  const std::vector<TensorInfo>& inputs() const { return inputs_; }
  const std::vector<TensorInfo>& outputs() const { return outputs_; }
  // Output shapes as found by the trial run (symbolic dims resolved to 1).
  const std::vector<std::vector<std::int64_t>>& output_shapes() const { return output_shapes_; }
  int opset() const { return opset_; }
  std::int64_t ir_version() const { return ir_version_; }
  const std::string& producer() const { return producer_; }
  // Operator → node count over the whole graph as stored (before folding).
  const std::map<std::string, int>& operator_counts() const { return operator_counts_; }
  int num_runtime_nodes() const { return static_cast<int>(nodes_.size()); }
  std::int64_t num_parameters() const { return num_parameters_; }

  // Index of a named input or output; -1 when absent.
  int FindInput(const std::string& name) const;
  int FindOutput(const std::string& name) const;
  // A named constant value (an initializer, or a result folded from constants); nullptr when absent or computed at
  // run time. Trainers read stored weights back through it.
  const Tensor* FindConstant(const std::string& name) const;

  // Implementation detail shared with OnnxSession (public so the evaluator's free functions can see it).
  enum class Op {
    kGemm, kMatMul, kAdd, kSub, kMul, kDiv, kElu, kRelu, kTanh, kSigmoid, kSplit, kConcat, kSlice, kIdentity,
    kClip, kReshape, kFlatten, kConstant
  };
  struct Node {
    Op op = Op::kIdentity;
    std::string name;
    std::string op_type;
    std::vector<int> inputs;   // value indices; -1: optional input left empty
    std::vector<int> outputs;  // value indices
    // Attributes this evaluator uses (defaults already applied).
    float alpha = 1.0f, beta = 1.0f;
    bool trans_a = false, trans_b = false;
    std::int64_t axis = 0;
    bool allow_zero = false;
    std::vector<std::int64_t> ints_a, ints_b, ints_c;  // opset < 10/13 attribute forms (Slice, Split)
    float clip_min = -3.402823466e38f, clip_max = 3.402823466e38f;
    // Gemm/MatMul with a constant 2-D B: B with the transposition applied, packed at load for the per-call product.
    PackedMatrix packed_b;
  };

 private:
  friend class OnnxSession;
  OnnxModel() = default;

  std::string source_;
  int opset_ = 0;
  std::int64_t ir_version_ = 0;
  std::string producer_;
  std::vector<TensorInfo> inputs_, outputs_;
  std::vector<std::vector<std::int64_t>> output_shapes_;
  std::vector<int> input_values_, output_values_;  // value indices of the graph inputs and outputs
  std::vector<std::string> value_names_;
  std::vector<Tensor> constants_;     // per value: initializers and folded results (empty for runtime values)
  std::vector<bool> is_constant_;
  std::vector<Node> nodes_;           // runtime nodes in topological order
  std::map<std::string, int> operator_counts_;
  std::int64_t num_parameters_ = 0;
};

// One user's evaluation state for one model.
class OnnxSession {
 public:
  explicit OnnxSession(std::shared_ptr<const OnnxModel> model);

  const OnnxModel& model() const { return *model_; }

  // Sets input `index` (float32) to `values`, shaped as the model declares (symbolic dims 1). A wrong number of
  // values throws InputError(model, input name, ...).
  void SetInput(int index, const float* values, std::int64_t count);
  // Evaluates every runtime node. Buffers are reused between calls: no allocation once shapes are steady.
  void Run();
  // Output `index` after Run().
  const Tensor& output(int index) const;

  // Convenience for single-input models: SetInput(0), Run(), output 0 (or the named output).
  const std::vector<float>& Evaluate(const std::vector<float>& input, int output_index = 0);

 private:
  std::shared_ptr<const OnnxModel> model_;
  std::vector<Tensor> values_;  // runtime values; constants are read from the model
  std::vector<const Tensor*> scratch_inputs_;  // per-node argument lists, kept to avoid allocating per call
  std::vector<Tensor*> scratch_outputs_;
};

}  // namespace locobench::policies::neural
