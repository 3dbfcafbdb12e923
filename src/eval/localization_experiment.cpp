#include "eval/localization_experiment.h"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>

#include "core/error.h"
#include "segmentation/depth_mask.h"
#include "segmentation/object_measures.h"
#include "segmentation/target_rules.h"
#include "sim/renderer.h"

namespace swoop {

namespace {

SceneObject target_object(const LocalizationConfig& c, double base_z) {
  const Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  switch (c.object) {
    case ObjectKind::bottle:
      return make_bottle(origin, base_z, c.bottle);
    case ObjectKind::teddy:
      return make_teddy(origin, base_z);
    case ObjectKind::cup:
      return make_cup(origin, base_z);
    case ObjectKind::box:
      return make_box(origin, base_z, {0.06, 0.09, 0.16}, 0.3);
    case ObjectKind::mesh:
      return make_mesh_object(c.mesh_path, c.mesh_class, origin, base_z, c.mesh_scale);
  }
  throw Error(ErrorCode::invalid_argument, "unknown object kind");
}

std::string coco_class(const LocalizationConfig& c) {
  switch (c.object) {
    case ObjectKind::bottle:
      return "bottle";
    case ObjectKind::teddy:
      return "teddy bear";
    case ObjectKind::cup:
      return "cup";
    case ObjectKind::box:
      return "";
    case ObjectKind::mesh:
      return c.mesh_class;
  }
  return "";
}

// Seeds that differ for every measurement and every use within it.
std::uint32_t seed_of(std::uint32_t seed, std::size_t position, int repetition, int use) {
  std::seed_seq sequence{seed, static_cast<std::uint32_t>(position), static_cast<std::uint32_t>(repetition),
                         static_cast<std::uint32_t>(use)};
  std::uint32_t out = 0;
  sequence.generate(&out, &out + 1);
  return out;
}

T_world_camera world_from_camera(const DronePose& pose, const PlannerConfig& planner) {
  return swoop::world_from_camera(pose, planner.mounting, planner.pose_convention);
}

// The drone at the grid point, heading so that its camera looks at the object (whatever the yaw sign
// convention of the configured pose convention is), or along +x.
DronePose grid_pose(const LocalizationConfig& c, double distance_m, double lateral_m) {
  DronePose pose;
  pose.position_m = {-distance_m, lateral_m, c.hover_height_m};
  if (!c.aim_at_object) return pose;
  const double yaw = std::atan2(-lateral_m, distance_m);
  const Eigen::Vector2d to_object = Eigen::Vector2d(distance_m, -lateral_m).normalized();
  double best = -2.0;
  for (double candidate : {yaw, -yaw}) {
    DronePose p = pose;
    p.attitude.yaw_rad = candidate;
    const Eigen::Vector3d axis = world_from_camera(p, c.planner).rotate(Eigen::Vector3d::UnitZ());
    const double alignment = axis.head<2>().normalized().dot(to_object);
    if (alignment > best) {
      best = alignment;
      pose.attitude.yaw_rad = candidate;
    }
  }
  return pose;
}

DronePose jittered(const DronePose& pose, double sigma_m, double sigma_rad, std::mt19937& rng) {
  std::normal_distribution<double> unit(0.0, 1.0);
  DronePose p = pose;
  for (int i = 0; i < 3; ++i) p.position_m[i] += sigma_m * unit(rng);
  p.attitude.roll_rad += sigma_rad * unit(rng);
  p.attitude.pitch_rad += sigma_rad * unit(rng);
  p.attitude.yaw_rad += sigma_rad * unit(rng);
  return p;
}

// Both contacts land on the object: within the tolerance of its true surface.
bool on_object(const SceneObject& object, const Eigen::Vector3d& p, double tolerance_m) {
  if (object.contains(p)) return true;
  for (int dx = -1; dx <= 1; ++dx) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dz = -1; dz <= 1; ++dz) {
        const Eigen::Vector3d step(dx, dy, dz);
        if (step.isZero() || object.contains(p + tolerance_m * step.normalized())) return true;
      }
    }
  }
  return false;
}

class Experiment {
 public:
  explicit Experiment(const LocalizationConfig& c)
      : config_(c),
        scene_(localization_scene(c)),
        intrinsics_(d455_color_640x480()),
        rays_(shared_ray_table(intrinsics_)),
        planner_(c.planner, intrinsics_),
        geometry_(c.segmenter.geometric) {
    if (c.masks != MaskSource::ideal && c.masks != MaskSource::degraded && c.masks != MaskSource::box) {
      SegmenterConfig s = c.segmenter;
      if (s.geometric.expected_length_m <= 0.0) {  // "bottle-sized": what a user tells the geometric segmenter
        const Eigen::Vector3d size = scene_.objects.front().bounds.sizes();
        s.geometric.expected_length_m = size.maxCoeff();
        s.geometric.expected_width_m = std::min(size.x(), size.y());
      }
      s.kind = c.masks == MaskSource::geometric  ? SegmenterKind::geometric
               : c.masks == MaskSource::maskrcnn ? SegmenterKind::maskrcnn
               : c.masks == MaskSource::yolox    ? SegmenterKind::yolox
                                                 : SegmenterKind::yoloseg;
      segmenter_ = make_segmenter(s);
    }
  }

  const SceneObject& target() const { return scene_.objects.front(); }

  LocalizationMeasurement measure(std::size_t position, int repetition, double distance, double lateral) {
    LocalizationMeasurement m;
    m.position = position;
    m.repetition = repetition;
    m.distance_m = distance;
    m.lateral_m = lateral;
    std::mt19937 rng(seed_of(config_.seed, position, repetition, 0));
    m.true_pose =
        jittered(grid_pose(config_, distance, lateral), config_.hover_jitter_m, config_.hover_jitter_rad, rng);
    m.reported_pose = jittered(m.true_pose, config_.mocap_noise_m, config_.mocap_noise_rad, rng);
    m.truth_m = target().centre_world.metres;
    const T_world_camera camera = world_from_camera(m.true_pose, config_.planner);
    const Eigen::Vector3d to_object = m.truth_m - camera.translation_m();
    m.view_direction = Eigen::Vector3d(to_object.x(), to_object.y(), 0.0).normalized();

    const RenderedFrame frame = render(scene_, *rays_, camera);
    const SensedFrame sensed = sense(frame.color_bgr, frame.depth_m, intrinsics_, config_.sensor,
                                     seed_of(config_.seed, position, repetition, 1));
    const cv::Mat truth_mask = frame.instance_mask(0);
    std::string why_none;
    const cv::Mat mask = mask_for(truth_mask, sensed, seed_of(config_.seed, position, repetition, 2), why_none);
    m.mask_iou = mask_iou(mask, truth_mask);
    plan(m, sensed, mask, why_none);
    return m;
  }

 private:
  cv::Mat mask_for(const cv::Mat& truth, const SensedFrame& sensed, std::uint32_t seed, std::string& why_none) const {
    switch (config_.masks) {
      case MaskSource::ideal:
        return truth;
      case MaskSource::degraded:
        return degrade_mask(truth, config_.mask_model, seed);
      case MaskSource::box:
        return box_mask(truth, sensed, seed, why_none);
      case MaskSource::geometric:
      case MaskSource::maskrcnn:
      case MaskSource::yoloseg:
      case MaskSource::yolox: {
        const auto instances = segmenter_->segment(sensed.color_bgr, sensed.depth, intrinsics_);
        const std::string wanted = config_.masks == MaskSource::geometric ? "" : coco_class(config_);
        const auto chosen = select_target(instances, wanted, TargetPolicy::highest_score);
        return chosen ? instances[*chosen].mask : cv::Mat::zeros(truth.size(), CV_8UC1);
      }
    }
    return truth;
  }

  // The object's box as a detector gives it (each edge off by a normal error), masked from depth as the yolox
  // segmenter does, through the target rules.
  cv::Mat box_mask(const cv::Mat& truth, const SensedFrame& sensed, std::uint32_t seed, std::string& why_none) const {
    std::mt19937 rng(seed);
    const cv::Rect box = cv::boundingRect(truth);
    std::normal_distribution<double> dx(0.0, config_.box_error * box.width), dy(0.0, config_.box_error * box.height);
    const cv::Point tl(cvRound(box.x + dx(rng)), cvRound(box.y + dy(rng)));
    const cv::Point br(cvRound(box.br().x + dx(rng)), cvRound(box.br().y + dy(rng)));
    const cv::Rect detected = cv::Rect(tl, br) & cv::Rect({0, 0}, truth.size());
    const GeometricSegmenter& geometry = geometry_(intrinsics_);
    const FrameGeometry frame = geometry.analyse(sensed.depth);
    std::vector<Instance> found = {mask_from_depth({coco_class(config_), -1, 0.9f, detected}, frame, geometry,
                                                   config_.segmenter.fusion.depth_mask)};
    measure_objects(found, frame, geometry.rays());
    why_none = target_refusal(found[0], "", TargetRules{});
    return why_none.empty() ? found[0].mask : cv::Mat::zeros(truth.size(), CV_8UC1);
  }

  void plan(LocalizationMeasurement& m, const SensedFrame& sensed, const cv::Mat& mask,
            const std::string& why_none) const {
    if (cv::countNonZero(mask) == 0) {
      m.status = "no_mask";
      m.reason = why_none.empty() ? "the mask is empty" : why_none;
      return;
    }
    try {
      const GraspPlan plan = planner_.plan(sensed.depth, mask, sensed.color_bgr, m.reported_pose);
      m.visible_centroid_m = plan.visible_centroid_world.metres;
      m.ours_m = plan.target_world.metres;
      m.centre_note = plan.centre_note;
      m.localized = plan.status != PlanStatus::too_few_points && plan.status != PlanStatus::degenerate_axes;
      m.planned = plan.usable();
      m.status = kPlanStatusNames.name(plan.status);
      m.reason = plan.reason;
      if (plan.contacts_world) {
        const double tol = config_.grasp_contact_tolerance_m;
        m.contacts_on_object = on_object(target(), plan.contacts_world->first.metres, tol) &&
                               on_object(target(), plan.contacts_world->second.metres, tol);
      }
    } catch (const Error& e) {
      m.status = kErrorCodeNames.name(e.code());
      m.reason = e.what();
    }
  }

  LocalizationConfig config_;
  Scene scene_;
  CameraIntrinsics intrinsics_;
  std::shared_ptr<const RayTable> rays_;  // shared with the segmenter and the planner of the same camera
  GraspPlanner planner_;
  std::unique_ptr<Segmenter> segmenter_;
  mutable GeometryForCamera geometry_;  // MaskSource::box: the frame's support, the depth masks (a cache)
};

}  // namespace

Scene localization_scene(const LocalizationConfig& c) {
  Scene scene;
  const double base = std::max(0.0, c.stand_height_m);
  scene.objects.push_back(target_object(c, base));
  // With distractors the stand is a table top wide enough to hold them too.
  if (base > 0.0) scene.objects.push_back(make_stand(Eigen::Vector2d::Zero(), base, c.distractors ? 0.9 : 0.35));
  if (c.distractors) {
    scene.objects.push_back(make_box({0.25, 0.35}, base, {0.12, 0.08, 0.18}, 0.4));
    scene.objects.push_back(make_cup({0.2, -0.3}, base));
  }
  return scene;
}

LocalizationRun run_localization(const LocalizationConfig& config, const Progress& progress) {
  Experiment experiment(config);
  LocalizationRun run{config, experiment.target(), {}};
  const LocalizationGrid& g = config.grid;
  const std::size_t total =
      g.distances_m.size() * g.laterals_m.size() * static_cast<std::size_t>(g.measurements_per_position);
  std::size_t position = 0;
  for (double distance : g.distances_m) {
    for (double lateral : g.laterals_m) {
      for (int r = 0; r < g.measurements_per_position; ++r) {
        run.measurements.push_back(experiment.measure(position, r, distance, lateral));
        if (progress) progress(run.measurements.size(), total);
      }
      ++position;
    }
  }
  return run;
}

}  // namespace swoop
