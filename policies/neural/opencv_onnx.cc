#include "policies/neural/opencv_onnx.h"

#include <opencv2/core/utils/logger.hpp>
#include <opencv2/dnn.hpp>

#include "common/error.h"

namespace locobench::policies::neural {

struct OpenCvOnnxModel::Impl {
  cv::dnn::Net net;
  std::string path;
};

OpenCvOnnxModel::OpenCvOnnxModel(const std::string& path) : impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  try {
    impl_->net = cv::dnn::readNetFromONNX(path);
  } catch (const cv::Exception& e) {
    throw InputError(path, "", std::string("OpenCV dnn cannot import the model: ") + e.what());
  }
  if (impl_->net.empty()) throw InputError(path, "", "OpenCV dnn imported an empty network");
  impl_->net.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
  impl_->net.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
}

OpenCvOnnxModel::~OpenCvOnnxModel() = default;

std::vector<float> OpenCvOnnxModel::Evaluate(const std::vector<float>& input, const std::string& output_name) {
  // setInput copies the blob, so wrapping the caller's buffer without a copy is safe.
  const cv::Mat blob(1, static_cast<int>(input.size()), CV_32F, const_cast<float*>(input.data()));
  impl_->net.setInput(blob);
  const cv::Mat out = impl_->net.forward(output_name);
  const cv::Mat flat = out.isContinuous() ? out : out.clone();
  return std::vector<float>(flat.ptr<float>(), flat.ptr<float>() + flat.total());
}

}  // namespace locobench::policies::neural
