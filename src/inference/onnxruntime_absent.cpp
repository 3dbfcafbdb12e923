// This build has no ONNX Runtime headers (CMake found none): every network runs on OpenCV DNN.
#include "core/error.h"
#include "inference/onnxruntime_network.h"

namespace swoop {

namespace {
constexpr const char* kWhyNot =
    "this build of swoop has no ONNX Runtime (CMake found no headers: run scripts/setup.sh, or build with "
    "ONNXRUNTIME_ROOT=/path/to/onnxruntime)";
}

std::unique_ptr<Network> load_onnxruntime_network(const std::string&, const NetworkOptions&) {
  throw Error(ErrorCode::invalid_config, kWhyNot);
}

EngineAvailability onnxruntime_availability(const std::string&) { return {false, "", kWhyNot}; }

}  // namespace swoop
