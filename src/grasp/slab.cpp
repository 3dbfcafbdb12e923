#include "grasp/slab.h"

namespace swoop {

std::vector<std::size_t> points_in_slab(const PointCloud& cloud, const Slab& slab) {
  std::vector<std::size_t> inside;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (slab.contains(cloud.points_m[i])) inside.push_back(i);
  }
  return inside;
}

}  // namespace swoop
