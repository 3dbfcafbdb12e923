#pragma once
// Mask R-CNN through OpenCV DNN: the TensorFlow Object Detection API model
// mask_rcnn_inception_v2_coco_2018_01_28 (frozen graph + OpenCV's text graph),
// the Mask R-CNN format OpenCV 4.6 can run. Outputs used: detection_out_final
// [1, 1, N, 7] (batch, class, score, normalised box) and detection_masks
// [N, classes, h, w] (sigmoid).

#include <opencv2/dnn.hpp>
#include <string>
#include <vector>

#include "core/config_table.h"
#include "segmentation/instance.h"

namespace swoop {

// The 90 COCO labels of the TF model, 0-based (person 0, bottle 43, teddy bear 87).
const std::vector<std::string>& coco90_labels();

struct MaskRcnnConfig {
  std::string weights_path;  // frozen graph (.pb); may be empty when the text graph carries its weights
  std::string graph_path;    // OpenCV text graph (.pbtxt)
  float score_threshold = 0.5f;
  float mask_threshold = 0.5f;
  int input_width_px = 0;  // 0: the frame's own size
  int input_height_px = 0;
  std::string compute = "cpu";  // cpu, opencl or cuda (when the OpenCV build has them)
  std::vector<std::string> labels = coco90_labels();
};

// The "segmentation.maskrcnn" section of the configuration.
const ConfigTable<MaskRcnnConfig>& mask_rcnn_fields();

class MaskRcnnSegmenter {
 public:
  // Throws swoop::Error: file_not_found, unsupported_format (OpenCV cannot read the graph),
  // invalid_config (a compute target this OpenCV build lacks, thresholds outside 0..1).
  explicit MaskRcnnSegmenter(const MaskRcnnConfig& config);

  // color_bgr: CV_8UC3. Throws swoop::Error(invalid_argument) for other images, and
  // corrupt_payload when the network's outputs do not have the expected layout.
  // Not thread-safe: one segmenter per thread.
  std::vector<Instance> segment(const cv::Mat& color_bgr) const;
  const MaskRcnnConfig& config() const { return config_; }

 private:
  std::vector<Instance> decode(const cv::Mat& detections, const cv::Mat& masks, const cv::Size& frame) const;

  MaskRcnnConfig config_;
  mutable cv::dnn::Net net_;  // forward() mutates the network's buffers
};

// Fills each instance's median_depth_m from a depth image (CV_16UC1 units or CV_32FC1 metres).
void assign_median_depth(std::vector<Instance>& instances, const cv::Mat& depth, double depth_scale_m_per_unit);

}  // namespace swoop
