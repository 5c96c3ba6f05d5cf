// Writing ONNX graphs from C++ through the ONNX protobuf schema: the seed's actor (ask1_actor.h) is built with it now,
// and the trainer will export its trained weights with the same code.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace locobench::policies::neural {

// A node attribute: int, float or list of ints.
struct OnnxAttribute {
  std::string name;
  std::variant<std::int64_t, float, std::vector<std::int64_t>> value;
};

class OnnxGraphBuilder {
 public:
  // opset: default-domain operator set version the graph is written against.
  OnnxGraphBuilder(std::string graph_name, int opset);

  // Graph inputs and outputs are float32 with fixed dims.
  void AddInput(const std::string& name, const std::vector<std::int64_t>& shape);
  void AddOutput(const std::string& name, const std::vector<std::int64_t>& shape);
  // Initializers (weights); return their name for use as node inputs.
  std::string AddInitializer(const std::string& name, const std::vector<std::int64_t>& shape,
                             const std::vector<float>& values);
  std::string AddInitializerInt64(const std::string& name, const std::vector<std::int64_t>& shape,
                                  const std::vector<std::int64_t>& values);
  // A node; its outputs are named "<name>:0", "<name>:1", ... unless `outputs` gives names. Returns the output names.
  std::vector<std::string> AddNode(const std::string& op_type, const std::string& name,
                                   const std::vector<std::string>& inputs, int num_outputs = 1,
                                   const std::vector<OnnxAttribute>& attributes = {},
                                   const std::vector<std::string>& outputs = {});
  // Free-form key/value metadata (provenance) stored in the model.
  void AddMetadata(const std::string& key, const std::string& value);
  void SetDocString(const std::string& doc) { doc_ = doc; }

  int opset() const { return opset_; }
  // The serialised ModelProto (deterministic: same calls give the same bytes).
  std::string Serialize() const;
  // Writes Serialize() to path; throws InputError(path, "", ...) when the file cannot be written.
  void Save(const std::string& path) const;

 private:
  struct Value {
    std::string name;
    std::vector<std::int64_t> shape;
  };
  struct Initializer {
    std::string name;
    std::vector<std::int64_t> shape;
    std::vector<float> f;
    std::vector<std::int64_t> i;
    bool is_int64 = false;
  };
  struct NodeRecord {
    std::string op_type, name;
    std::vector<std::string> inputs, outputs;
    std::vector<OnnxAttribute> attributes;
  };
  std::string graph_name_;
  int opset_;
  std::string doc_;
  std::vector<Value> inputs_, outputs_;
  std::vector<Initializer> initializers_;
  std::vector<NodeRecord> nodes_;
  std::vector<std::pair<std::string, std::string>> metadata_;
};

}  // namespace locobench::policies::neural
