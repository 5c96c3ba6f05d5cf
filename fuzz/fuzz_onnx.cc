// The ONNX loader (policies/neural/onnx_model.h: protobuf, graph checks, initializer sizes) on arbitrary bytes.
// Seeds: policies/*/policy.onnx.
#include "common/error.h"
#include "policies/neural/onnx_model.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    locobench::policies::neural::OnnxModel::FromBytes(std::string(reinterpret_cast<const char*>(data), size),
                                                      "fuzz.onnx");
  } catch (const locobench::InputError&) {
  }
  return 0;
}
