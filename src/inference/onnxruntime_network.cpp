#include "inference/onnxruntime_network.h"

#include <dlfcn.h>

#include <cstdlib>
#include <cstring>
#include <mutex>
#include <optional>

#include "core/error.h"
#include "inference/model_file.h"

#define ORT_API_MANUAL_INIT
#include <onnxruntime_cxx_api.h>
#undef ORT_API_MANUAL_INIT

namespace swoop {

namespace {

struct Runtime {
  std::string library;
  std::string version;
  Ort::Env* env = nullptr;  // never destroyed: sessions may outlive any static of ours
};

std::string library_to_load(const std::string& requested) {
  if (!requested.empty()) return requested;
  if (const char* env = std::getenv("SWOOP_ONNXRUNTIME_LIBRARY"); env && *env) return env;
  return SWOOP_ONNXRUNTIME_DEFAULT_LIBRARY;
}

// The process's ONNX Runtime, loaded on first use; nullopt and why_not when it cannot be.
std::optional<Runtime> load_runtime(const std::string& requested, std::string& why_not) {
  static std::mutex mutex;
  static std::optional<Runtime> loaded;
  const std::lock_guard lock(mutex);
  const std::string library = library_to_load(requested);
  if (loaded) {
    if (requested.empty() || requested == loaded->library) return loaded;
    why_not = "ONNX Runtime is already loaded from " + loaded->library + ", not " + requested + " (one per process)";
    return std::nullopt;
  }
  void* handle = dlopen(library.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* error = dlerror();
    why_not = "cannot load ONNX Runtime " + library + ": " + (error ? error : "unknown error") +
              " (scripts/setup.sh installs it; SWOOP_ONNXRUNTIME_LIBRARY names another)";
    return std::nullopt;
  }
  using GetApiBase = const OrtApiBase* (*)();
  const auto get_base = reinterpret_cast<GetApiBase>(dlsym(handle, "OrtGetApiBase"));
  const OrtApiBase* base = get_base ? get_base() : nullptr;
  const OrtApi* api = base ? base->GetApi(ORT_API_VERSION) : nullptr;
  if (!api) {
    why_not =
        library + (base ? " is ONNX Runtime " + std::string(base->GetVersionString()) +
                              ", older than the API version " + std::to_string(ORT_API_VERSION) + " this build uses"
                        : " is not ONNX Runtime (no OrtGetApiBase)");
    dlclose(handle);
    return std::nullopt;
  }
  Ort::InitApi(api);
  loaded = Runtime{library, base->GetVersionString(), new Ort::Env(ORT_LOGGING_LEVEL_ERROR, "swoop")};
  return loaded;
}

Runtime runtime(const std::string& requested) {
  std::string why_not;
  std::optional<Runtime> rt = load_runtime(requested, why_not);
  if (!rt) throw Error(ErrorCode::invalid_config, why_not);
  return *rt;
}

class OnnxRuntimeNetwork : public Network {
 public:
  OnnxRuntimeNetwork(const Runtime& rt, const std::string& path, const NetworkOptions& options) : version_(rt.version) {
    Ort::SessionOptions session_options;
    session_options.SetIntraOpNumThreads(options.threads);
    session_options.SetInterOpNumThreads(1);
    session_options.SetGraphOptimizationLevel(GraphOptimizationLevel::ORT_ENABLE_ALL);
    // Between frames the pool sleeps instead of spinning: it shares the cores with the planner.
    session_options.AddConfigEntry("session.intra_op.allow_spinning", "0");
    compute_ = choose_provider(session_options, options.compute);
    const std::string model = read_model_file(path);
    try {
      session_.emplace(*rt.env, model.data(), model.size(), session_options);
    } catch (const Ort::Exception& e) {
      throw Error(ErrorCode::unsupported_format, path + ": ONNX Runtime cannot load this model: " + e.what());
    }
    Ort::AllocatorWithDefaultOptions allocator;
    for (std::size_t i = 0; i < session_->GetInputCount(); ++i) {
      inputs_.push_back(session_->GetInputNameAllocated(i, allocator).get());
      input_shapes_.push_back(session_->GetInputTypeInfo(i).GetTensorTypeAndShapeInfo().GetShape());
    }
    for (std::size_t i = 0; i < session_->GetOutputCount(); ++i) {
      outputs_.push_back(session_->GetOutputNameAllocated(i, allocator).get());
    }
  }

  std::vector<Tensor> run(const std::vector<NetworkInput>& inputs,
                          const std::vector<std::string>& output_names) override {
    const Ort::MemoryInfo memory = Ort::MemoryInfo::CreateCpu(OrtArenaAllocator, OrtMemTypeDefault);
    std::vector<const char*> in_names, out_names;
    std::vector<Ort::Value> values;
    for (const NetworkInput& in : inputs) {
      in_names.push_back(in.name.empty() ? inputs_.front().c_str() : in.name.c_str());
      const Tensor& t = *in.tensor;
      values.push_back(Ort::Value::CreateTensor<float>(memory, const_cast<float*>(t.data()), t.element_count(),
                                                       t.shape.data(), t.shape.size()));
    }
    for (const std::string& name : output_names) out_names.push_back(name.c_str());
    if (output_names.empty()) {
      for (const std::string& name : outputs_) out_names.push_back(name.c_str());
    }
    std::vector<Ort::Value> out;
    try {
      out = session_->Run(Ort::RunOptions{nullptr}, in_names.data(), values.data(), values.size(), out_names.data(),
                          out_names.size());
    } catch (const Ort::Exception& e) {
      throw Error(ErrorCode::corrupt_payload, std::string("ONNX Runtime run failed: ") + e.what());
    }
    std::vector<Tensor> tensors;
    for (std::size_t i = 0; i < out.size(); ++i) tensors.push_back(to_tensor(out[i], out_names[i]));
    return tensors;
  }

  Engine engine() const override { return Engine::onnxruntime; }
  std::string compute() const override { return compute_; }
  std::string engine_version() const override { return "onnxruntime " + version_; }
  std::vector<std::int64_t> input_shape(const std::string& name) const override {
    for (std::size_t i = 0; i < inputs_.size(); ++i) {
      if (inputs_[i] == name || (name.empty() && i == 0)) return input_shapes_[i];
    }
    return {};
  }
  std::string note() const override { return note_; }

 private:
  // The execution provider for `compute`; CUDA missing from this build of ONNX Runtime falls back to the CPU.
  std::string choose_provider(Ort::SessionOptions& session_options, const std::string& compute) {
    if (compute == "cpu") return "cpu";
    if (compute != "cuda") {
      throw Error(ErrorCode::invalid_config, "compute '" + compute + "' is not an ONNX Runtime provider (cpu, cuda)");
    }
    try {
      session_options.AppendExecutionProvider_CUDA(OrtCUDAProviderOptions{});
      return "cuda";
    } catch (const Ort::Exception& e) {
      note_ = "ONNX Runtime " + version_ + " has no usable CUDA provider (" + e.what() +
              "); running on the CPU (the official onnxruntime-linux-x64-gpu build has it: "
              "SWOOP_ONNXRUNTIME_LIBRARY=/its/lib/libonnxruntime.so.1)";
      return "cpu";
    }
  }

  static Tensor to_tensor(Ort::Value& value, const char* name) {
    const Ort::TensorTypeAndShapeInfo info = value.GetTensorTypeAndShapeInfo();
    if (info.GetElementType() != ONNX_TENSOR_ELEMENT_DATA_TYPE_FLOAT) {
      throw Error(ErrorCode::corrupt_payload, std::string("network output ") + name + " is not float32");
    }
    Tensor t = Tensor::zeros(info.GetShape());
    std::memcpy(t.data(), value.GetTensorData<float>(), t.element_count() * sizeof(float));
    return t;
  }

  std::string version_;
  std::string compute_;
  std::string note_;
  std::optional<Ort::Session> session_;
  std::vector<std::string> inputs_, outputs_;
  std::vector<std::vector<std::int64_t>> input_shapes_;
};

}  // namespace

std::unique_ptr<Network> load_onnxruntime_network(const std::string& path, const NetworkOptions& options) {
  return std::make_unique<OnnxRuntimeNetwork>(runtime(options.onnxruntime_library), path, options);
}

EngineAvailability onnxruntime_availability(const std::string& library) {
  std::string why_not;
  const std::optional<Runtime> rt = load_runtime(library, why_not);
  return rt ? EngineAvailability{true, rt->version, ""} : EngineAvailability{false, "", why_not};
}

}  // namespace swoop
