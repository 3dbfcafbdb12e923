#include "cloud/grid_key.h"

#include "core/error.h"

namespace swoop::detail {

void require_grid_fits(const Eigen::Vector3d& extent_m, double cell_size_m, const char* what) {
  if ((extent_m / cell_size_m).maxCoeff() + 2.0 >= static_cast<double>(kCellsPerAxis)) {
    throw Error(ErrorCode::invalid_argument,
                std::string(what) + " of " + std::to_string(cell_size_m) + " m is too small for a cloud this large");
  }
}

}  // namespace swoop::detail
