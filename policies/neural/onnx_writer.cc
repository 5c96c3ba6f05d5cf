#include "policies/neural/onnx_writer.h"

#include <google/protobuf/io/zero_copy_stream_impl_lite.h>
#include <onnx/onnx_pb.h>

#include <bit>
#include <cstring>

#include "common/error.h"
#include "common/output_file.h"

namespace locobench::policies::neural {
namespace {

void SetShape(onnx::ValueInfoProto* info, const std::string& name, const std::vector<std::int64_t>& shape) {
  info->set_name(name);
  auto* tensor_type = info->mutable_type()->mutable_tensor_type();
  tensor_type->set_elem_type(onnx::TensorProto::FLOAT);
  auto* proto_shape = tensor_type->mutable_shape();
  for (std::int64_t d : shape) proto_shape->add_dim()->set_dim_value(d);
}

template <typename T>
std::string RawBytes(const std::vector<T>& values) {
  static_assert(std::endian::native == std::endian::little, "ONNX raw_data is little-endian");
  std::string raw(values.size() * sizeof(T), '\0');
  std::memcpy(raw.data(), values.data(), raw.size());
  return raw;
}

}  // namespace

OnnxGraphBuilder::OnnxGraphBuilder(std::string graph_name, int opset)
    : graph_name_(std::move(graph_name)), opset_(opset) {}

void OnnxGraphBuilder::AddInput(const std::string& name, const std::vector<std::int64_t>& shape) {
  inputs_.push_back({name, shape});
}

void OnnxGraphBuilder::AddOutput(const std::string& name, const std::vector<std::int64_t>& shape) {
  outputs_.push_back({name, shape});
}

std::string OnnxGraphBuilder::AddInitializer(const std::string& name, const std::vector<std::int64_t>& shape,
                                             const std::vector<float>& values) {
  std::int64_t n = 1;
  for (std::int64_t d : shape) n *= d;
  LOCO_DEMAND(n == static_cast<std::int64_t>(values.size()), "initializer " + name + ": values do not fill its shape");
  initializers_.push_back({name, shape, values, {}, false});
  return name;
}

std::string OnnxGraphBuilder::AddInitializerInt64(const std::string& name, const std::vector<std::int64_t>& shape,
                                                  const std::vector<std::int64_t>& values) {
  std::int64_t n = 1;
  for (std::int64_t d : shape) n *= d;
  LOCO_DEMAND(n == static_cast<std::int64_t>(values.size()), "initializer " + name + ": values do not fill its shape");
  initializers_.push_back({name, shape, {}, values, true});
  return name;
}

std::vector<std::string> OnnxGraphBuilder::AddNode(const std::string& op_type, const std::string& name,
                                                   const std::vector<std::string>& inputs, int num_outputs,
                                                   const std::vector<OnnxAttribute>& attributes,
                                                   const std::vector<std::string>& outputs) {
  NodeRecord node{op_type, name, inputs, outputs, attributes};
  if (node.outputs.empty()) {
    for (int k = 0; k < num_outputs; ++k) node.outputs.push_back(name + ":" + std::to_string(k));
  }
  nodes_.push_back(node);
  return node.outputs;
}

void OnnxGraphBuilder::AddMetadata(const std::string& key, const std::string& value) {
  metadata_.emplace_back(key, value);
}

std::string OnnxGraphBuilder::Serialize() const {
  onnx::ModelProto model;
  // IR version 8 goes with opsets up to 18 (ONNX 1.13).
  model.set_ir_version(opset_ <= 15 ? 7 : 8);
  model.set_producer_name("locobench");
  model.set_producer_version("0.1");
  model.set_doc_string(doc_);
  auto* opset = model.add_opset_import();
  opset->set_domain("");
  opset->set_version(opset_);
  for (const auto& [key, value] : metadata_) {
    auto* entry = model.add_metadata_props();
    entry->set_key(key);
    entry->set_value(value);
  }
  onnx::GraphProto* graph = model.mutable_graph();
  graph->set_name(graph_name_);
  for (const Value& v : inputs_) SetShape(graph->add_input(), v.name, v.shape);
  for (const Value& v : outputs_) SetShape(graph->add_output(), v.name, v.shape);
  for (const Initializer& init : initializers_) {
    onnx::TensorProto* t = graph->add_initializer();
    t->set_name(init.name);
    for (std::int64_t d : init.shape) t->add_dims(d);
    t->set_data_type(init.is_int64 ? onnx::TensorProto::INT64 : onnx::TensorProto::FLOAT);
    t->set_raw_data(init.is_int64 ? RawBytes(init.i) : RawBytes(init.f));
  }
  for (const NodeRecord& n : nodes_) {
    onnx::NodeProto* node = graph->add_node();
    node->set_op_type(n.op_type);
    node->set_name(n.name);
    for (const std::string& in : n.inputs) node->add_input(in);
    for (const std::string& out : n.outputs) node->add_output(out);
    for (const OnnxAttribute& a : n.attributes) {
      onnx::AttributeProto* attr = node->add_attribute();
      attr->set_name(a.name);
      if (const auto* i = std::get_if<std::int64_t>(&a.value)) {
        attr->set_type(onnx::AttributeProto::INT);
        attr->set_i(*i);
      } else if (const auto* f = std::get_if<float>(&a.value)) {
        attr->set_type(onnx::AttributeProto::FLOAT);
        attr->set_f(*f);
      } else {
        attr->set_type(onnx::AttributeProto::INTS);
        for (std::int64_t v : std::get<std::vector<std::int64_t>>(a.value)) attr->add_ints(v);
      }
    }
  }
  std::string bytes;
  // Deterministic serialisation: map fields in a fixed order, so the same graph gives the same file.
  {
    google::protobuf::io::StringOutputStream stream(&bytes);
    google::protobuf::io::CodedOutputStream coded(&stream);
    coded.SetSerializationDeterministic(true);
    model.SerializeToCodedStream(&coded);
  }
  return bytes;
}

void OnnxGraphBuilder::Save(const std::string& path) const { WriteFileAtomically(path, Serialize()); }

}  // namespace locobench::policies::neural
