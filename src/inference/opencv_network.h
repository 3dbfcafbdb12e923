#pragma once
// OpenCV DNN as a Network engine, and where its networks run.

#include <memory>
#include <opencv2/dnn.hpp>

#include "inference/network.h"

namespace swoop {

// "cpu", "opencl" or "cuda"; throws swoop::Error(invalid_config) for one this OpenCV build lacks.
void choose_opencv_compute(cv::dnn::Net& net, const std::string& compute);
// Throws load_network's errors. `note`: why it runs here rather than where it was asked to.
std::unique_ptr<Network> load_opencv_network(const std::string& path, const NetworkOptions& options,
                                             std::string note = "");

}  // namespace swoop
