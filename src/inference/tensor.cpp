#include "inference/tensor.h"

#include "core/error.h"

namespace swoop {

namespace {

std::vector<int> mat_sizes(const std::vector<std::int64_t>& shape) {
  std::vector<int> sizes;
  for (std::int64_t d : shape) {
    if (d < 0 || d > INT32_MAX) throw Error(ErrorCode::invalid_argument, "a tensor cannot be " + shape_text(shape));
    sizes.push_back(static_cast<int>(d));
  }
  if (sizes.empty()) sizes.push_back(1);      // a scalar: one value
  if (sizes.size() == 1) sizes.push_back(1);  // cv::Mat has at least two dimensions
  return sizes;
}

}  // namespace

Tensor Tensor::zeros(std::vector<std::int64_t> shape) {
  const std::vector<int> sizes = mat_sizes(shape);
  Tensor t;
  t.values = cv::Mat(static_cast<int>(sizes.size()), sizes.data(), CV_32F, cv::Scalar(0));
  t.shape = std::move(shape);
  return t;
}

Tensor Tensor::of_blob(const cv::Mat& blob) {
  if (blob.type() != CV_32F || !blob.isContinuous()) {
    throw Error(ErrorCode::invalid_argument, "a tensor is made of a continuous float32 blob");
  }
  Tensor t;
  t.values = blob;
  for (int i = 0; i < blob.dims; ++i) t.shape.push_back(blob.size[i]);
  return t;
}

cv::Mat Tensor::blob() const {
  const std::vector<int> sizes = mat_sizes(shape);
  return cv::Mat(static_cast<int>(sizes.size()), sizes.data(), CV_32F, const_cast<float*>(data()));
}

std::string shape_text(const std::vector<std::int64_t>& shape) {
  std::string text = "[";
  for (std::size_t i = 0; i < shape.size(); ++i) text += (i ? ", " : "") + std::to_string(shape[i]);
  return text + "]";
}

}  // namespace swoop
