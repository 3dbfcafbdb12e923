#pragma once
// Which instance may be the target: only an object a gripper can take. Not one
// lying mostly on a support plane (a box whose depth is the table top), not one
// larger than an object, without a named class not one of a class no drone
// grasps (people, animals, vehicles, furniture, appliances), and a detection
// only where its mask agrees with its box: a mask that holds the neighbour it
// touches, or only what stands inside a table-sized box, is someone else's.
// A wrong object is worse than a refusal, so every refusal says why.

#include <optional>
#include <string>
#include <vector>

#include "core/config_table.h"
#include "segmentation/instance.h"

namespace swoop {

// COCO's classes that are never a drone's target unless asked for by name.
const std::vector<std::string>& default_never_targets();

struct TargetRules {
  double max_extent_m = 0.6;       // larger in 3-D: not an object (the geometric clusters' own bound)
  double max_support_share = 0.5;  // more of its depth on a support plane: the support itself
  // A detection's mask, by its bounding box: it covers at least min_box_cover of the detection's box, and at most
  // max_box_beyond of it lies outside that box grown by a tenth on each side (depth masks reach that far). A
  // detection of an earlier frame is compared by size only: its place is off by the motion since.
  double min_box_cover = 0.5;
  double max_box_beyond = 0.3;
  std::vector<std::string> never_targets = default_never_targets();  // without a named class
};

// The "vision.target_rules" section of the configuration.
const ConfigTable<TargetRules>& target_rules_fields();

// Why `instance` may not be the target; empty when it may. `class_name`: the class asked for, empty for any (an
// instance of another class is simply not a candidate, and gets no refusal).
std::string target_refusal(const Instance& instance, const std::string& class_name, const TargetRules& rules);

// The chosen instance among those of `class_name` (any when empty) that the rules allow; nullopt when none.
std::optional<std::size_t> select_target(const std::vector<Instance>& instances, const std::string& class_name,
                                         TargetPolicy policy, const TargetRules& rules = {});

// Why each instance of `class_name` (any when empty) was refused: "; dining table 2: ..." per instance; empty when
// none was.
std::string refusal_note(const std::vector<Instance>& instances, const std::string& class_name,
                         const TargetRules& rules = {});

}  // namespace swoop
