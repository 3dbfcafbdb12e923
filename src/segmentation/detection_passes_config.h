#pragma once
// The settings of detection_passes.h, apart so that the detector's settings can hold them.

#include "core/config_table.h"

namespace swoop {

struct DetectionPassesConfig {
  bool tiles = false;          // tiles over the whole frame when no target is tracked (+1 pass per tile)
  int tile_px = 208;           // a tile's side in frame pixels (416 / 208: twice the whole frame's scale, and more)
  double tile_overlap = 0.25;  // of a tile's side, shared with its neighbour: an object on a seam is whole in one
  bool zoom = true;            // a crop around the tracked target (+1 pass)
  double zoom_context = 3.0;   // the crop's side in multiples of the target's larger side (a third of the input)
  int min_zoom_crop_px = 64;   // the crop's side at least (tiny far targets: the network's input / 6.5)
};

// The "segmentation.yolox.passes" section of the configuration.
const ConfigTable<DetectionPassesConfig>& detection_passes_fields();

}  // namespace swoop
