#pragma once
// Euclidean clustering: points closer than a link distance belong together,
// transitively. A mask that leaks onto the background behind an object gives
// an object cloud in two pieces; the object is the main one.

#include <vector>

#include "cloud/point_cloud.h"

namespace swoop {

struct EuclideanClusters {
  std::vector<int> label;  // per point, 0..count-1, in order of first point
  std::vector<std::size_t> sizes;
  std::size_t largest() const;  // the label with most points (the first of equals); requires count > 0
};

// link_m > 0. Near-linear: neighbours are looked for in the 27 grid cells of size link_m around each point.
EuclideanClusters euclidean_clusters(const PointCloud& cloud, double link_m);

// The points of one cluster, with their colours and pixels.
PointCloud cluster_points(const PointCloud& cloud, const EuclideanClusters& clusters, std::size_t label);

}  // namespace swoop
