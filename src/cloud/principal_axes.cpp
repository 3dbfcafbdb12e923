#include "cloud/principal_axes.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <limits>
#include <numeric>

#include "core/error.h"

namespace swoop {

namespace {

// The component of largest magnitude is made positive, so equal clouds give equal axes.
Eigen::Vector3d canonical_sign(const Eigen::Vector3d& axis) {
  Eigen::Index largest = 0;
  axis.cwiseAbs().maxCoeff(&largest);
  return axis[largest] < 0.0 ? Eigen::Vector3d(-axis) : axis;
}

}  // namespace

PrincipalAxes principal_axes(const PointCloud& cloud) {
  if (cloud.empty()) throw Error(ErrorCode::invalid_argument, "principal axes of an empty cloud");
  PrincipalAxes result;
  result.centroid_m = centroid(cloud);
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const auto& p : cloud.points_m) {
    const Eigen::Vector3d d = p - result.centroid_m;
    covariance.noalias() += d * d.transpose();
  }
  covariance /= static_cast<double>(cloud.size());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  solver.computeDirect(covariance);
  const Eigen::Matrix3d eigenvectors = solver.eigenvectors();

  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const auto& p : cloud.points_m) {
    const Eigen::Vector3d t = eigenvectors.transpose() * (p - result.centroid_m);
    lo = lo.cwiseMin(t);
    hi = hi.cwiseMax(t);
  }
  const Eigen::Vector3d extents = hi - lo;
  std::array<int, 3> order{0, 1, 2};
  // Ties in extent fall back to the larger variance (higher eigenvalue index).
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return extents[a] > extents[b] || (extents[a] == extents[b] && a > b); });
  for (int i = 0; i < 2; ++i) {
    result.axes.col(i) = canonical_sign(eigenvectors.col(order[i]));
    result.extents_m[i] = extents[order[i]];
  }
  result.axes.col(2) = result.axes.col(0).cross(result.axes.col(1));
  result.extents_m[2] = extents[order[2]];
  const Eigen::Vector3d mid_local = (hi + lo) * 0.5;
  result.box_center_m = result.centroid_m + eigenvectors * mid_local;
  return result;
}

}  // namespace swoop
