#include "segmentation/dnn_support.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace swoop {

std::string read_model_file(const std::string& path) {
  if (!std::filesystem::exists(path)) throw Error(ErrorCode::file_not_found, path + ": no such file");
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  if (!in) throw Error(ErrorCode::unreadable_file, path + ": cannot be read");
  return text.str();
}

void choose_compute(cv::dnn::Net& net, const std::string& compute) {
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

}  // namespace swoop
