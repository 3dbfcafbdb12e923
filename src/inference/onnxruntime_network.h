#pragma once
// ONNX Runtime as a Network engine. The library is loaded when the first
// network asks for it, not when swoop starts: commands that run no network do
// not pay for it, and a user points swoop at another build (the official GPU
// one) without rebuilding. One library per process: the first one loaded.

#include <memory>

#include "inference/network.h"

namespace swoop {

// Throws load_network's errors.
std::unique_ptr<Network> load_onnxruntime_network(const std::string& path, const NetworkOptions& options);

}  // namespace swoop
