#pragma once
// A tiny YOLOX ONNX model the tests build themselves, with the real export's
// input and output layout: "images" [1, 3, S, S] -> "output" [1, N, 85] over the
// stride 8, 16 and 32 grids (N = sum (S / stride)^2). The rows are constants:
// a full-size Conv with zero weights gives one zero, a 1x1 Conv spreads it over
// N x 85 channels with the rows as bias, and a Reshape lays them out. Only ops a
// real export uses.

#include <cmath>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "support/tiny_yolo_seg.h"

namespace swoop::test {

// One raw row as the network emits it: grid cell, offsets and log sizes, scores.
struct TinyYoloxRow {
  int stride = 8;
  int grid_x = 0, grid_y = 0;
  float tx = 0.5f, ty = 0.5f, w_cells = 1.0f, h_cells = 1.0f;  // sizes in cells: tw = log(w_cells)
  float objectness = 0.9f;
  int class_id = 39;  // bottle
  float class_score = 0.95f;
};

// The row of a box in frame pixels, the frame letterboxed into the input at `scale` (64 px for 640: 0.1).
inline TinyYoloxRow tiny_yolox_row_for(const cv::Rect& frame_box, int stride, int class_id, float score,
                                       double scale = 0.1) {
  const double cx = (frame_box.x + frame_box.width / 2.0) * scale, cy = (frame_box.y + frame_box.height / 2.0) * scale;
  const int gx = static_cast<int>(cx / stride), gy = static_cast<int>(cy / stride);
  return {stride,
          gx,
          gy,
          static_cast<float>(cx / stride - gx),
          static_cast<float>(cy / stride - gy),
          static_cast<float>(frame_box.width * scale / stride),
          static_cast<float>(frame_box.height * scale / stride),
          score,
          class_id,
          1.0f};
}

inline int tiny_yolox_rows(int size) {
  return (size / 8) * (size / 8) + (size / 16) * (size / 16) + (size / 32) * (size / 32);
}

inline void write_tiny_yolox(const std::string& path, int size, const std::vector<TinyYoloxRow>& detections) {
  constexpr int kRow = 85;
  const int n = tiny_yolox_rows(size);
  std::vector<float> rows(static_cast<std::size_t>(n * kRow), 0.0f);
  for (const TinyYoloxRow& d : detections) {
    int first = 0;
    for (int stride : {8, 16}) {
      if (stride < d.stride) first += (size / stride) * (size / stride);
    }
    const int r = first + d.grid_y * (size / d.stride) + d.grid_x;
    float* p = &rows[static_cast<std::size_t>(r * kRow)];
    p[0] = d.tx, p[1] = d.ty, p[2] = std::log(d.w_cells), p[3] = std::log(d.h_cells), p[4] = d.objectness;
    p[5 + d.class_id] = d.class_score;
  }
  onnx::ModelProto model;
  model.set_ir_version(7);
  model.add_opset_import()->set_version(12);
  onnx::GraphProto& g = *model.mutable_graph();
  g.set_name("tiny_yolox");
  const std::int64_t s = size, channels = static_cast<std::int64_t>(n) * kRow;
  add_value(g.mutable_input(), "images", {1, 3, s, s});
  add_value(g.mutable_output(), "output", {1, n, kRow});
  add_tensor(g, "zero_w", {1, 3, s, s}, std::vector<float>(static_cast<std::size_t>(3 * s * s), 0.0f));
  add_tensor(g, "zero_b", {1}, {0.0f});
  add_conv(g, "zero_w", "zero_b", "zero", s);
  add_tensor(g, "rows_w", {channels, 1, 1, 1}, std::vector<float>(static_cast<std::size_t>(channels), 0.0f));
  add_tensor(g, "rows_b", {channels}, rows);
  add_conv(g, "rows_w", "rows_b", "rows", 1, "zero");
  onnx::TensorProto* shape = g.add_initializer();
  shape->set_name("rows_shape");
  shape->set_data_type(onnx::TensorProto::INT64);
  shape->add_dims(3);
  for (std::int64_t d : {std::int64_t{1}, std::int64_t{n}, std::int64_t{kRow}}) shape->add_int64_data(d);
  onnx::NodeProto* reshape = g.add_node();
  reshape->set_op_type("Reshape");
  reshape->add_input("rows");
  reshape->add_input("rows_shape");
  reshape->add_output("output");
  std::ofstream out(path, std::ios::binary);
  model.SerializeToOstream(&out);
}

// A 64 px model that always sees a bottle at `box_px` of a 640-px-wide frame (scale 0.1, the letterbox in the
// top-left corner): one stride-32 row whose offsets and sizes, in cells, put it there.
inline void write_tiny_yolox_seeing(const std::string& path, double x, double y, double width, double height) {
  const auto cells = [](double frame_px) { return static_cast<float>(frame_px * 0.1 / 32.0); };
  write_tiny_yolox(
      path, 64,
      {{32, 0, 0, cells(x + width / 2.0), cells(y + height / 2.0), cells(width), cells(height), 0.9f, 39, 0.95f}});
}

}  // namespace swoop::test
