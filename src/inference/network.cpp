#include "inference/network.h"

#include "core/error.h"
#include "inference/onnxruntime_network.h"
#include "inference/opencv_network.h"

namespace swoop {

std::unique_ptr<Network> load_network(const std::string& path, const NetworkOptions& options) {
  if (options.threads < 0) throw Error(ErrorCode::invalid_config, "a network's threads must be >= 0 (0: the engine's)");
  switch (options.engine) {
    case Engine::opencv:
      return load_opencv_network(path, options);
    case Engine::onnxruntime:
      return load_onnxruntime_network(path, options);
    case Engine::automatic:
      break;
  }
  // OpenCL is OpenCV's alone; elsewhere ONNX Runtime where it can be loaded.
  if (options.compute == "opencl") return load_opencv_network(path, options);
  const EngineAvailability onnxruntime = onnxruntime_availability(options.onnxruntime_library);
  if (onnxruntime.available) return load_onnxruntime_network(path, options);
  return load_opencv_network(path, options, "running on OpenCV DNN: " + onnxruntime.why_not);
}

}  // namespace swoop
