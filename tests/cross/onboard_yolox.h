#pragma once
// The YOLOX configuration both cross tools run: YOLOX-Nano from the shared models on ONNX Runtime, one thread (the
// same work on each architecture), depth masks (no prompted model).

#include "vision/perception.h"

namespace swoop::test {

inline PerceptionConfig onboard_yolox() {
  PerceptionConfig config;
  config.segmenter.kind = SegmenterKind::yolox;
  config.segmenter.masks = InstanceMasks::depth;
  config.segmenter.yolox.network.engine = Engine::onnxruntime;
  config.segmenter.yolox.network.threads = 1;
  return config;
}

}  // namespace swoop::test
