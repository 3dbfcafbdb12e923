#pragma once
// A float32 tensor: its shape and its values, row-major, held in a cv::Mat's
// storage so that OpenCV's blobs and ONNX Runtime's tensors pass through
// without a copy.

#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace swoop {

struct Tensor {
  std::vector<std::int64_t> shape;
  cv::Mat values;  // continuous CV_32F; values.total() is the product of the shape

  // Zero-filled; throws swoop::Error(invalid_argument) for a negative dimension.
  static Tensor zeros(std::vector<std::int64_t> shape);
  // An N-dimensional CV_32F blob (cv::dnn::blobFromImage's, a network's output), sharing its storage.
  static Tensor of_blob(const cv::Mat& blob);
  // The tensor as an N-dimensional blob, sharing its storage (what OpenCV DNN takes).
  cv::Mat blob() const;

  std::size_t element_count() const { return values.total(); }
  float* data() { return values.ptr<float>(); }
  const float* data() const { return values.ptr<float>(); }
};

// "[1, 3, 416, 416]"
std::string shape_text(const std::vector<std::int64_t>& shape);

}  // namespace swoop
