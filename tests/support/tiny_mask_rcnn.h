#pragma once
// A tiny Mask R-CNN that OpenCV DNN runs through the same code path as the real
// TF model: a text graph whose weights are in the graph (float_val), with the
// real model's output names and layouts. It "detects" red: the score of class
// `class_id` is score_gain * (mean R - mean G) over the image, for one prior box of
// `box_px` pixels at the image centre, and that class's mask is the sigmoid of
// 0.05 * (R - G) - 2 inside the box. Every other class scores 0; id 11, unused in COCO,
// is the background DetectionOutput requires.

#include <sstream>
#include <string>

namespace swoop::test {

inline std::string tensor(const std::string& dims, const std::string& values, const char* type = "DT_FLOAT") {
  return std::string("tensor { dtype: ") + type + " tensor_shape { " + dims + " } " + values + " }";
}

inline std::string floats(int n, int hot, double value_r, double value_g) {
  // HWIO weights of a 1x1 convolution from RGB to n channels: only channel `hot` sees R and G.
  std::ostringstream s;
  for (int input = 0; input < 3; ++input) {
    for (int c = 0; c < n; ++c) {
      const double w = c != hot ? 0.0 : input == 0 ? value_r : input == 1 ? value_g : 0.0;
      s << "float_val: " << w << " ";
    }
  }
  return s.str();
}

inline std::string repeated(int n, int hot, double hot_value, double other = 0.0) {
  std::ostringstream s;
  for (int c = 0; c < n; ++c) s << "float_val: " << (c == hot ? hot_value : other) << " ";
  return s.str();
}

inline std::string const_node(const std::string& name, const std::string& value, const char* type = "DT_FLOAT") {
  return "node { name: \"" + name + "\" op: \"Const\" attr { key: \"dtype\" value { type: " + type +
         " } } attr { key: \"value\" value { " + value + " } } }\n";
}

inline std::string conv_node(const std::string& name, const std::string& input, const std::string& weights,
                             const char* padding) {
  return "node { name: \"" + name + "\" op: \"Conv2D\" input: \"" + input + "\" input: \"" + weights +
         "\" attr { key: \"data_format\" value { s: \"NHWC\" } } attr { key: \"padding\" value { s: \"" + padding +
         "\" } } attr { key: \"strides\" value { list { i: 1 i: 1 i: 1 i: 1 } } } }\n";
}

inline std::string bias_node(const std::string& name, const std::string& input, const std::string& bias) {
  return "node { name: \"" + name + "\" op: \"BiasAdd\" input: \"" + input + "\" input: \"" + bias +
         "\" attr { key: \"data_format\" value { s: \"NHWC\" } } }\n";
}

inline std::string tiny_mask_rcnn_graph(int classes = 90, int class_id = 43, int box_px = 32,
                                        double score_gain = 0.048) {
  const std::string n = std::to_string(classes);
  std::string g =
      "node { name: \"image_tensor\" op: \"Placeholder\" attr { key: \"dtype\" value { type: DT_FLOAT } } }\n";
  g += const_node("gap/axes", tensor("dim { size: 2 }", "int_val: 1 int_val: 2", "DT_INT32"), "DT_INT32");
  g += "node { name: \"gap\" op: \"Mean\" input: \"image_tensor\" input: \"gap/axes\" "
       "attr { key: \"keep_dims\" value { b: true } } }\n";
  // Scores from the mean colour; DetectionOutput needs layers, not Const nodes, as inputs.
  g += const_node("conf/w", tensor("dim { size: 1 } dim { size: 1 } dim { size: 3 } dim { size: " + n + " }",
                                   floats(classes, class_id, score_gain, -score_gain)));
  g += conv_node("conf/conv", "gap", "conf/w", "VALID");
  g += const_node("conf/b", tensor("dim { size: " + n + " }", repeated(classes, class_id, 0.0)));
  g += bias_node("conf/add", "conf/conv", "conf/b");
  g += "node { name: \"conf\" op: \"Flatten\" input: \"conf/add\" }\n";
  g += const_node("loc/w",
                  tensor("dim { size: 1 } dim { size: 1 } dim { size: 3 } dim { size: 4 }", repeated(12, -1, 0.0)));
  g += conv_node("loc/conv", "gap", "loc/w", "VALID");
  g += const_node("loc/b", tensor("dim { size: 4 }", repeated(4, -1, 0.0)));
  g += bias_node("loc/add", "loc/conv", "loc/b");
  g += "node { name: \"loc\" op: \"Flatten\" input: \"loc/add\" }\n";
  const std::string size = "float_val: " + std::to_string(box_px);
  g += "node { name: \"priors\" op: \"PriorBox\" input: \"gap\" input: \"image_tensor\" "
       "attr { key: \"width\" value { " +
       tensor("dim { size: 1 }", size) +
       " } } "
       "attr { key: \"height\" value { " +
       tensor("dim { size: 1 }", size) +
       " } } "
       "attr { key: \"variance\" value { " +
       tensor("dim { size: 4 }", "float_val: 0.1 float_val: 0.1 float_val: 0.2 float_val: 0.2") +
       " } } "
       "attr { key: \"clip\" value { b: false } } attr { key: \"flip\" value { b: false } } }\n";
  g += "node { name: \"detection_out_final\" op: \"DetectionOutput\" input: \"loc\" input: \"conf\" input: \"priors\" "
       "attr { key: \"num_classes\" value { i: " +
       n +
       " } } attr { key: \"share_location\" value { b: true } } "
       "attr { key: \"background_label_id\" value { i: 11 } } attr { key: \"nms_threshold\" value { f: 0.5 } } "
       "attr { key: \"top_k\" value { i: 10 } } attr { key: \"code_type\" value { s: \"CENTER_SIZE\" } } "
       "attr { key: \"keep_top_k\" value { i: 10 } } attr { key: \"confidence_threshold\" value { f: 0.01 } } }\n";
  g += const_node("crop_size", tensor("dim { size: 2 }", "int_val: 15 int_val: 15", "DT_INT32"), "DT_INT32");
  g += "node { name: \"crops\" op: \"CropAndResize\" input: \"image_tensor\" input: \"detection_out_final\" "
       "input: \"crop_size\" }\n";
  g += const_node("mask/w", tensor("dim { size: 1 } dim { size: 1 } dim { size: 3 } dim { size: " + n + " }",
                                   floats(classes, class_id, 0.05, -0.05)));
  g += conv_node("mask/conv", "crops", "mask/w", "SAME");
  g += const_node("mask/b", tensor("dim { size: " + n + " }", repeated(classes, class_id, -2.0)));
  g += bias_node("mask/add", "mask/conv", "mask/b");
  g += "node { name: \"detection_masks\" op: \"Sigmoid\" input: \"mask/add\" }\n";
  return g;
}

}  // namespace swoop::test
