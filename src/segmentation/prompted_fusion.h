#pragma once
// Masks from prompts, cleaned with depth. Each detection's box prompts the
// model, and the detection's depth mask is found within the model's mask: a
// banana lying on a bottle is the banana, not the two. Each geometric cluster
// that no detection explains prompts the model with a point deep inside it;
// where the mask that comes back covers only part of the cluster (touching
// objects, which depth joins), that part is one object unless a point in the
// rest prompts it back (a label, a face of one object), a few objects per
// cluster at most. The depth keeps the last word: a mask's pixels off the
// support, depth-connected, or none.

#include <vector>

#include "core/config_table.h"
#include "segmentation/detection_fusion.h"
#include "segmentation/prompted_mask_model.h"

namespace swoop {

struct PromptedFusionConfig {
  PromptedMaskConfig model;
  // In a stream (swoop vision), the prompted segmentation on its own thread, each frame's clusters named from its
  // newest instances (prompted_track.h); swoop plan runs it inline.
  bool own_thread = true;
  double max_age_s = 1.5;  // older prompted instances name nothing
  int max_prompts = 24;    // decoder passes per frame (each about 40 ms on these CPUs)
  int max_objects_per_cluster = 6;
  double one_object_cover = 0.85;    // a mask covering this share of what is left of a cluster: all of it is one object
  double min_object_share = 0.05;    // a part smaller than this share of its cluster joins the rest
  int edge_px = 2;                   // a detection's mask grown by this before depth draws the edge
  double max_part_taken_back = 0.5;  // a part the mask of the rest's box takes back more of is no object of its own
};

// The "segmentation.prompted" section.
const ConfigTable<PromptedFusionConfig>& prompted_fusion_fields();

// What fuse_detections gives, with masks from the model's prompts: detection instances first (highest score
// first), then the objects of the unexplained clusters. Each instance measured (object_measures.h).
std::vector<Instance> fuse_prompted(const std::vector<Detection>& detections, const std::vector<Instance>& clusters,
                                    const FrameGeometry& frame, const GeometricSegmenter& geometry,
                                    const PromptedMaskModel& model, const ImageEmbedding& embedding,
                                    const PromptedFusionConfig& config, const FusionConfig& fusion = {});

// Whether the model's files are there and an engine that runs it loads; else why not.
bool prompted_masks_available(const PromptedMaskConfig& config, std::string& why_not);

}  // namespace swoop
