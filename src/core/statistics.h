#pragma once
// Order statistics for timing summaries and robust estimates.

#include <algorithm>
#include <cmath>
#include <vector>

namespace swoop {

// The q-quantile (0 <= q <= 1) by linear interpolation between order statistics; 0 for no values.
inline double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double position = q * static_cast<double>(v.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, v.size() - 1);
  return v[below] + (position - static_cast<double>(below)) * (v[above] - v[below]);
}

inline double median(std::vector<double> v) { return quantile(std::move(v), 0.5); }

}  // namespace swoop
