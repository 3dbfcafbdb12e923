#pragma once
// A tiny YOLOv5-seg ONNX model the tests build themselves (no weights can be
// downloaded here), with the real export's input and output names and layouts:
// "images" [1, 3, S, S] -> "output0" [1, 1, 5 + 80 + 2] and "output1"
// [1, 2, S/4, S/4]. One constant detection row (a "bottle", class 39 of COCO's
// 80, at a fixed box) comes from a full-size Conv with zero weights and the row
// as its bias; the first mask prototype is the mean red of each 4x4 block, so
// the mask is where the image is red. Only ops a real export uses: Conv, Reshape.

#include <onnx/onnx_pb.h>

#include <fstream>
#include <string>
#include <vector>

namespace swoop::test {

struct TinyYoloBox {
  float cx_px, cy_px, w_px, h_px;  // in network-input pixels
};

inline void add_tensor(onnx::GraphProto& g, const std::string& name, const std::vector<std::int64_t>& dims,
                       const std::vector<float>& values) {
  onnx::TensorProto* t = g.add_initializer();
  t->set_name(name);
  t->set_data_type(onnx::TensorProto::FLOAT);
  for (std::int64_t d : dims) t->add_dims(d);
  for (float v : values) t->add_float_data(v);
}

inline void add_value(google::protobuf::RepeatedPtrField<onnx::ValueInfoProto>* list, const std::string& name,
                      const std::vector<std::int64_t>& dims) {
  onnx::ValueInfoProto* v = list->Add();
  v->set_name(name);
  onnx::TypeProto_Tensor* t = v->mutable_type()->mutable_tensor_type();
  t->set_elem_type(onnx::TensorProto::FLOAT);
  for (std::int64_t d : dims) t->mutable_shape()->add_dim()->set_dim_value(d);
}

inline void add_conv(onnx::GraphProto& g, const std::string& weights, const std::string& bias, const std::string& out,
                     std::int64_t kernel, const std::string& input = "images") {
  onnx::NodeProto* n = g.add_node();
  n->set_op_type("Conv");
  n->add_input(input);
  n->add_input(weights);
  n->add_input(bias);
  n->add_output(out);
  for (const char* name : {"kernel_shape", "strides"}) {
    onnx::AttributeProto* a = n->add_attribute();
    a->set_name(name);
    a->set_type(onnx::AttributeProto::INTS);
    a->add_ints(kernel);
    a->add_ints(kernel);
  }
}

// Writes the model to `path`; `size` is the square input (a multiple of 4).
inline void write_tiny_yolo_seg(const std::string& path, int size, const TinyYoloBox& box, float objectness = 0.9f) {
  constexpr int kClasses = 80, kPrototypes = 2, kBottle = 39;
  constexpr int kRow = 5 + kClasses + kPrototypes;
  onnx::ModelProto model;
  model.set_ir_version(7);
  model.add_opset_import()->set_version(12);
  onnx::GraphProto& g = *model.mutable_graph();
  g.set_name("tiny_yolov5_seg");
  const std::int64_t s = size;
  add_value(g.mutable_input(), "images", {1, 3, s, s});
  add_value(g.mutable_output(), "output0", {1, 1, kRow});
  add_value(g.mutable_output(), "output1", {1, kPrototypes, s / 4, s / 4});

  std::vector<float> row(kRow, 0.0f);
  row[0] = box.cx_px, row[1] = box.cy_px, row[2] = box.w_px, row[3] = box.h_px, row[4] = objectness;
  row[5 + kBottle] = 0.95f;
  row[5 + kClasses] = 8.0f;  // mask logit = 8 (red - 0.5)
  add_tensor(g, "det_w", {kRow, 3, s, s}, std::vector<float>(static_cast<std::size_t>(kRow * 3 * s * s), 0.0f));
  add_tensor(g, "det_b", {kRow}, row);
  add_conv(g, "det_w", "det_b", "det_raw", s);
  onnx::TensorProto* shape = g.add_initializer();
  shape->set_name("det_shape");
  shape->set_data_type(onnx::TensorProto::INT64);
  shape->add_dims(3);
  for (std::int64_t d : {1, 1, kRow}) shape->add_int64_data(d);
  onnx::NodeProto* reshape = g.add_node();
  reshape->set_op_type("Reshape");
  reshape->add_input("det_raw");
  reshape->add_input("det_shape");
  reshape->add_output("output0");

  std::vector<float> proto_w(static_cast<std::size_t>(kPrototypes * 3 * 16), 0.0f);
  for (int i = 0; i < 16; ++i) proto_w[static_cast<std::size_t>(i)] = 1.0f / 16;  // prototype 0, channel 0 (red)
  add_tensor(g, "proto_w", {kPrototypes, 3, 4, 4}, proto_w);
  add_tensor(g, "proto_b", {kPrototypes}, {-0.5f, 0.0f});
  add_conv(g, "proto_w", "proto_b", "output1", 4);

  std::ofstream out(path, std::ios::binary);
  model.SerializeToOstream(&out);
}

}  // namespace swoop::test
