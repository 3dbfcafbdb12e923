#pragma once
// The paper's localization experiment (REFERENCE.md, "Numbers reported"), in
// simulation with ground truth: a drone hovering at each position of a grid in
// front of an object, the camera mounted as in the original, several
// measurements per position with fresh sensor noise, hover jitter and
// motion-capture noise on the reported pose; every measurement runs the whole
// perception core, and both centre estimates are compared with the truth.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/enum_names.h"
#include "grasp/grasp_planner.h"
#include "segmentation/segmenter.h"
#include "sim/mask_model.h"
#include "sim/scene.h"
#include "sim/sensor_model.h"

namespace swoop {

enum class ObjectKind { bottle, teddy, cup, box, mesh };
inline constexpr EnumNames<ObjectKind, 5> kObjectNames{{{{ObjectKind::bottle, "bottle"},
                                                         {ObjectKind::teddy, "teddy"},
                                                         {ObjectKind::cup, "cup"},
                                                         {ObjectKind::box, "box"},
                                                         {ObjectKind::mesh, "mesh"}}},
                                                       "object"};

// ideal: the rendered mask; degraded: it, as Mask R-CNN's look; box: a detector's box (the object's, off by the
// detector's typical error) masked from depth, as --segment yolox does; the rest: that segmenter on the frame.
enum class MaskSource { ideal, degraded, box, geometric, maskrcnn, yoloseg, yolox };
inline constexpr EnumNames<MaskSource, 7> kMaskSourceNames{{{{MaskSource::ideal, "ideal"},
                                                             {MaskSource::degraded, "degraded"},
                                                             {MaskSource::box, "box"},
                                                             {MaskSource::geometric, "geometric"},
                                                             {MaskSource::maskrcnn, "maskrcnn"},
                                                             {MaskSource::yoloseg, "yoloseg"},
                                                             {MaskSource::yolox, "yolox"}}},
                                                           "mask source"};

struct LocalizationGrid {
  // The paper's 42 positions: 0.6 to 1.8 m in front of the object along x, -1.5 to 1.5 m across.
  std::vector<double> distances_m{0.6, 0.84, 1.08, 1.32, 1.56, 1.8};
  std::vector<double> laterals_m{-1.5, -1.0, -0.5, 0.0, 0.5, 1.0, 1.5};
  int measurements_per_position = 19;  // ~800 in all, as the paper's 766 and 862
};

struct LocalizationConfig {
  ObjectKind object = ObjectKind::bottle;
  BottleShape bottle;                 // ObjectKind::bottle
  std::string mesh_path;              // ObjectKind::mesh
  std::string mesh_class = "bottle";  // its COCO class, for maskrcnn
  double mesh_scale = 1.0;
  MaskSource masks = MaskSource::degraded;
  LocalizationGrid grid;
  double hover_height_m = 0.85;
  double stand_height_m = 0.0;  // > 0: the object stands on a stand of this height (35 cm square)
  bool distractors = false;     // a box and a cup beside the object (on a stand: a 90 cm table holds all three)
  bool aim_at_object = true;    // yaw towards the object; false: yaw 0 (along +x) at every position
  double hover_jitter_m = 0.01, hover_jitter_rad = 0.01;  // the true pose around the grid point
  double mocap_noise_m = 0.001, mocap_noise_rad = 0.002;  // the reported pose around the true one
  DepthSensorModel sensor;
  MaskDegradation mask_model;
  // MaskSource::box: each edge of the object's box moved by a normal error of this share of its side (YOLOX's
  // boxes on the real frames are off by 5-10 % of the side).
  double box_error = 0.08;
  // For geometric, maskrcnn, yoloseg and yolox (its kind is set from `masks`). Without a size prior of its own, the
  // geometric segmenter is told the target's size, as a user would say "bottle-sized".
  SegmenterConfig segmenter;
  PlannerConfig planner;
  double grasp_contact_tolerance_m = 0.01;  // a contact this close to the true surface lands on the object
  std::uint32_t seed = 1;
};

struct LocalizationMeasurement {
  std::size_t position = 0;  // index into the grid (distance-major)
  int repetition = 0;
  double distance_m = 0.0, lateral_m = 0.0;
  DronePose true_pose, reported_pose;
  Eigen::Vector3d truth_m = Eigen::Vector3d::Zero();          // object centre, world frame
  Eigen::Vector3d view_direction = Eigen::Vector3d::UnitX();  // horizontal, camera -> object
  bool localized = false;  // the filtered cloud was large enough for a centre estimate
  bool planned = false;    // and a usable grasp plan came out of it
  std::string status;      // the plan's status (ok, too_wide, ...), or "no_mask", "error"
  std::string reason;      // why not
  double mask_iou = 0.0;
  Eigen::Vector3d visible_centroid_m = Eigen::Vector3d::Zero();  // the paper's estimate, world frame
  Eigen::Vector3d ours_m = Eigen::Vector3d::Zero();              // what swoop sends: the round section, or its fallback
  std::string centre_note;                                       // why the round section was not sent, when it was not
  bool contacts_on_object = false;
};

struct LocalizationRun {
  LocalizationConfig config;
  SceneObject target;  // its truth and size
  std::vector<LocalizationMeasurement> measurements;
};

using Progress = std::function<void(std::size_t done, std::size_t total)>;

// Throws swoop::Error for an unusable configuration (a mesh that cannot be read, maskrcnn without its model).
LocalizationRun run_localization(const LocalizationConfig& config, const Progress& progress = {});

// The scene of the experiment: the object at the world origin (on its stand), optional distractors.
Scene localization_scene(const LocalizationConfig& config);

}  // namespace swoop
