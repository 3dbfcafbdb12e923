#pragma once
// A neural network loaded from an ONNX file, run by one of two engines behind
// one interface: ONNX Runtime (fast on the CPU, every operator of current
// exports, CUDA with its GPU build) or OpenCV DNN (in Debian; CPU, OpenCL, CUDA
// where the OpenCV build has them). The segmenters decode outputs; this runs them.

#include <memory>
#include <string>
#include <vector>

#include "core/enum_names.h"
#include "inference/tensor.h"

namespace swoop {

enum class Engine {
  automatic,    // ONNX Runtime where this build and machine have it, else OpenCV DNN
  onnxruntime,  // ONNX Runtime, or an error
  opencv,       // OpenCV DNN
};
inline constexpr EnumNames<Engine, 3> kEngineNames{
    {{{Engine::automatic, "auto"}, {Engine::onnxruntime, "onnxruntime"}, {Engine::opencv, "opencv"}}}, "engine"};

struct NetworkOptions {
  Engine engine = Engine::automatic;
  // cpu, cuda (either engine, where its build has it) or opencl (OpenCV). ONNX Runtime without its CUDA provider
  // runs on the CPU and says so in Network::note().
  std::string compute = "cpu";
  // ONNX Runtime: the session's threads; OpenCV: its worker threads, process-wide. 0: the engine's own choice.
  int threads = 0;
  // The ONNX Runtime library to load; empty: $SWOOP_ONNXRUNTIME_LIBRARY, else the one this build was made with.
  std::string onnxruntime_library;
};

struct NetworkInput {
  std::string name;
  const Tensor* tensor;
};

class Network {
 public:
  virtual ~Network() = default;
  // Runs the network on named inputs; returns the named outputs in the order asked. Throws
  // swoop::Error(corrupt_payload) when the engine refuses the inputs or fails (a shape the model does not take).
  virtual std::vector<Tensor> run(const std::vector<NetworkInput>& inputs,
                                  const std::vector<std::string>& output_names) = 0;
  virtual Engine engine() const = 0;
  // Where it really runs ("cpu" after a fallback), and "onnxruntime 1.30.0" or "opencv 4.6.0".
  virtual std::string compute() const = 0;
  virtual std::string engine_version() const = 0;
  // A declared input's shape, -1 for a dynamic dimension; empty when the engine cannot tell (OpenCV).
  virtual std::vector<std::int64_t> input_shape(const std::string& name) const = 0;
  // Why it does not run where it was asked to (a missing CUDA provider); empty when it does.
  virtual std::string note() const = 0;
};

// The network in the ONNX file `path`, on the engine the options name. Throws swoop::Error: file_not_found and
// unreadable_file for the file, unsupported_format for a file the engine cannot load, invalid_config for an
// engine or compute this build or machine lacks (engine onnxruntime where ONNX Runtime cannot be loaded).
std::unique_ptr<Network> load_network(const std::string& path, const NetworkOptions& options);

// Whether ONNX Runtime can be loaded (the library of `library`, as NetworkOptions::onnxruntime_library says), and
// if not, why: "this build has no ONNX Runtime headers", "cannot load /opt/...: no such file".
struct EngineAvailability {
  bool available = false;
  std::string version;  // "1.30.0" when available
  std::string why_not;
};
EngineAvailability onnxruntime_availability(const std::string& library = "");

}  // namespace swoop
