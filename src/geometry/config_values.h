#pragma once
// Eigen vectors in configuration tables (core/config_table.h): [x, y, z].

#include <Eigen/Core>

#include "core/config_table.h"

namespace swoop {

template <>
struct ConfigValue<Eigen::Vector3d> {
  static nlohmann::json write(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
  static Eigen::Vector3d read(const nlohmann::json& j) {
    if (!j.is_array() || j.size() != 3) throw std::invalid_argument("must be an array of 3 numbers");
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) v[i] = ConfigValue<double>::read(j[static_cast<std::size_t>(i)]);
    return v;
  }
};

}  // namespace swoop
