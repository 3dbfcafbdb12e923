#include "inference/opencv_network.h"

#include <algorithm>

#include "core/error.h"
#include "inference/model_file.h"

namespace swoop {

namespace {

class OpenCvNetwork : public Network {
 public:
  OpenCvNetwork(cv::dnn::Net net, std::string compute, std::string note)
      : net_(std::move(net)), compute_(std::move(compute)), note_(std::move(note)) {}

  std::vector<Tensor> run(const std::vector<NetworkInput>& inputs,
                          const std::vector<std::string>& output_names) override {
    std::vector<cv::Mat> out;
    try {
      for (const NetworkInput& in : inputs) net_.setInput(in.tensor->blob(), in.name);
      const std::vector<cv::String> names = output_names.empty()
                                                ? net_.getUnconnectedOutLayersNames()
                                                : std::vector<cv::String>(output_names.begin(), output_names.end());
      net_.forward(out, names);
    } catch (const cv::Exception& e) {
      throw Error(ErrorCode::corrupt_payload, "OpenCV DNN forward pass failed: " + e.msg);
    }
    std::vector<Tensor> tensors;
    for (const cv::Mat& m : out) tensors.push_back(Tensor::of_blob(m.isContinuous() ? m : m.clone()));
    return tensors;
  }
  Engine engine() const override { return Engine::opencv; }
  std::string compute() const override { return compute_; }
  std::string engine_version() const override { return std::string("opencv ") + CV_VERSION; }
  std::vector<std::int64_t> input_shape(const std::string&) const override { return {}; }
  std::string note() const override { return note_; }

 private:
  cv::dnn::Net net_;
  std::string compute_;
  std::string note_;
};

}  // namespace

void choose_opencv_compute(cv::dnn::Net& net, const std::string& compute) {
  using namespace cv::dnn;
  auto require = [&](Backend backend, Target target) {
    const auto targets = getAvailableTargets(backend);
    if (std::find(targets.begin(), targets.end(), target) == targets.end()) {
      throw Error(ErrorCode::invalid_config, "compute '" + compute + "' is not available in this OpenCV build");
    }
    net.setPreferableBackend(backend);
    net.setPreferableTarget(target);
  };
  if (compute == "cpu") return require(DNN_BACKEND_OPENCV, DNN_TARGET_CPU);
  if (compute == "opencl") return require(DNN_BACKEND_OPENCV, DNN_TARGET_OPENCL);
  if (compute == "cuda") return require(DNN_BACKEND_CUDA, DNN_TARGET_CUDA);
  throw Error(ErrorCode::invalid_config, "unknown compute '" + compute + "' (expected cpu, opencl or cuda)");
}

std::unique_ptr<Network> load_opencv_network(const std::string& path, const NetworkOptions& options, std::string note) {
  const std::string model = read_model_file(path);
  cv::dnn::Net net;
  try {
    net = cv::dnn::readNetFromONNX(model.data(), model.size());
  } catch (const cv::Exception& e) {
    throw Error(ErrorCode::unsupported_format, path + ": OpenCV DNN cannot load this model: " + e.msg);
  }
  choose_opencv_compute(net, options.compute);
  if (options.threads > 0) cv::setNumThreads(options.threads);
  return std::make_unique<OpenCvNetwork>(std::move(net), options.compute, std::move(note));
}

}  // namespace swoop
