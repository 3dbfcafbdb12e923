#include "segmentation/target_rules.h"

#include <algorithm>
#include <cmath>

namespace swoop {

namespace {

std::string percent(double share) { return std::to_string(static_cast<int>(std::lround(100.0 * share))) + " %"; }

std::string metres(double m) {
  const long cm = std::lround(100.0 * m);
  return std::to_string(cm / 100) + "." + (cm % 100 < 10 ? "0" : "") + std::to_string(cm % 100) + " m";
}

double area(const cv::Rect& r) { return static_cast<double>(r.area()); }

// The detection's box and the mask's: what the mask misses of the box, what of the mask lies beyond it.
std::string box_disagreement(const Instance& inst, const TargetRules& rules) {
  cv::Rect box = *inst.detection_box_px;
  const cv::Rect mask_box = inst.box_px;
  if (box.area() == 0 || mask_box.area() == 0) return {};
  if (!inst.detection_on_this_frame) {  // by size only: the box centred on the mask
    box.x = mask_box.x + mask_box.width / 2 - box.width / 2;
    box.y = mask_box.y + mask_box.height / 2 - box.height / 2;
  }
  const double cover = area(mask_box & box) / area(box);
  if (cover < rules.min_box_cover) {
    return "its mask spans " + percent(cover) + " of its detection box (at least " + percent(rules.min_box_cover) +
           "): the box holds something else, or is the support";
  }
  const int dx = (box.width + 9) / 10, dy = (box.height + 9) / 10;
  const cv::Rect grown(box.x - dx, box.y - dy, box.width + 2 * dx, box.height + 2 * dy);
  const double beyond = 1.0 - area(mask_box & grown) / area(mask_box);
  if (beyond > rules.max_box_beyond) {
    return percent(beyond) + " of its mask lies beyond its detection box (at most " + percent(rules.max_box_beyond) +
           "): the mask holds a neighbour";
  }
  return {};
}

bool candidate(const Instance& inst, const std::string& class_name) {
  return class_name.empty() || inst.class_name == class_name;
}

}  // namespace

const std::vector<std::string>& default_never_targets() {
  static const std::vector<std::string> classes = {
      "person", "bicycle", "car",           "motorcycle",   "airplane",  "bus",           "train",
      "truck",  "boat",    "traffic light", "fire hydrant", "stop sign", "parking meter", "bench",
      "bird",   "cat",     "dog",           "horse",        "sheep",     "cow",           "elephant",
      "bear",   "zebra",   "giraffe",       "chair",        "couch",     "bed",           "dining table",
      "toilet", "tv",      "microwave",     "oven",         "toaster",   "sink",          "refrigerator"};
  return classes;
}

std::string target_refusal(const Instance& inst, const std::string& class_name, const TargetRules& rules) {
  if (!inst.plannable()) return inst.mask_problem;
  if (class_name.empty() &&
      std::find(rules.never_targets.begin(), rules.never_targets.end(), inst.class_name) != rules.never_targets.end()) {
    return "a " + inst.class_name + " is no target unless asked for by name (vision.target_rules.never_targets)";
  }
  const ObjectMeasures& m = inst.measures;
  if (m.measured && m.support_share > rules.max_support_share) {
    return percent(m.support_share) + " of its depth lies on a support plane (at most " +
           percent(rules.max_support_share) + "): it is the surface, not an object on it";
  }
  if (m.measured && m.extent_m > rules.max_extent_m) {
    return metres(m.extent_m) + " across, larger than an object (at most " + metres(rules.max_extent_m) + ")";
  }
  return inst.detection_box_px ? box_disagreement(inst, rules) : std::string();
}

std::optional<std::size_t> select_target(const std::vector<Instance>& instances, const std::string& class_name,
                                         TargetPolicy policy, const TargetRules& rules) {
  std::optional<std::size_t> best;
  for (std::size_t i = 0; i < instances.size(); ++i) {
    if (!candidate(instances[i], class_name) || !target_refusal(instances[i], class_name, rules).empty()) continue;
    if (!best || better_target(instances[i], instances[*best], policy)) best = i;
  }
  return best;
}

std::string refusal_note(const std::vector<Instance>& instances, const std::string& class_name,
                         const TargetRules& rules) {
  std::string note;
  for (std::size_t i = 0; i < instances.size(); ++i) {
    if (!candidate(instances[i], class_name)) continue;
    const std::string why = target_refusal(instances[i], class_name, rules);
    if (!why.empty()) note += "; " + instances[i].class_name + " " + std::to_string(i) + ": " + why;
  }
  return note;
}

const ConfigTable<TargetRules>& target_rules_fields() {
  static const ConfigTable<TargetRules> table = [] {
    ConfigTable<TargetRules> t;
    t.value("max_extent_m", "m", "an instance larger in 3-D is no object to grasp", &TargetRules::max_extent_m,
            Bound::positive)
        .value("max_support_share", "", "an instance with more of its depth on a support plane is that surface",
               &TargetRules::max_support_share, Bound::fraction)
        .value("min_box_cover", "", "a detection's mask spans at least this share of its box",
               &TargetRules::min_box_cover, Bound::fraction)
        .value("max_box_beyond", "", "and at most this share of the mask lies beyond the box (grown by a tenth)",
               &TargetRules::max_box_beyond, Bound::fraction)
        .custom(
            "never_targets", "", "classes never the target unless asked for by name (a list of class names)",
            [](const TargetRules& r) { return nlohmann::json(r.never_targets); },
            [](TargetRules& r, const nlohmann::json& j) {
              if (!j.is_array()) throw std::invalid_argument("must be a list of class names");
              std::vector<std::string> names;
              for (const nlohmann::json& name : j) names.push_back(ConfigValue<std::string>::read(name));
              r.never_targets = std::move(names);
            });
    return t;
  }();
  return table;
}

}  // namespace swoop
