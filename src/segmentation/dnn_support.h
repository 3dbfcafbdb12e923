#pragma once
// What the OpenCV DNN backends share: reading model files, choosing where the
// network runs.

#include <opencv2/dnn.hpp>
#include <string>

namespace swoop {

// The whole file; throws swoop::Error(file_not_found / unreadable_file).
std::string read_model_file(const std::string& path);
// "cpu", "opencl" or "cuda"; throws swoop::Error(invalid_config) for one this OpenCV build lacks.
void choose_compute(cv::dnn::Net& net, const std::string& compute);

}  // namespace swoop
