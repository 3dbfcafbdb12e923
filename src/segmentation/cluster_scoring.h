#pragma once
// Which clusters are objects to grasp, what they are called, and how likely each is the target: support bodies
// and clusters of the wrong size dropped, a class by size, a score from how fully a cluster fills its box and how
// well it matches the size prior.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "segmentation/geometric_segmenter_config.h"
#include "segmentation/instance.h"
#include "segmentation/object_clusters.h"
#include "segmentation/support_planes.h"

namespace swoop {

// The body of a stand or table: its top at a raised surface's height, as wide as that surface. Support, never an
// object to grasp. Heights are the floor frame's z (up the floor's normal) plus the floor's offset.
bool holds_up_a_surface(const Cluster& c, const std::vector<Plane>& planes, double threshold_m);

// Extents per axis of the floor's frame, smallest first, from the 5th to the 95th percentile divided by 0.9
// (the whole extent of evenly spread points): what the size prior judges, unmoved by the few flying pixels at
// an object's edge that min and max follow.
Eigen::Vector3d robust_extents(std::vector<Eigen::Vector3f> points);  // by value: reordered

// How well a measured extent matches the expected one: a Gaussian in the log of their ratio, sigma 0.2 (a 20 %
// misfit costs 40 %): sharp enough that a box 18 % shorter than the bottle it stands beside loses to the bottle,
// whose own extents at 2 m are read within a few percent.
double size_match(double measured_m, double expected_m);

// small_object (< 12 cm), object (< 30 cm), large_object, by the largest extent.
std::string size_class(double extent_m);

// The instance a cluster is (class, score, box, median depth; no mask yet), or none when the config drops it
// (too few pixels, on the image border, a support's body, out of the size range).
std::optional<Instance> instance_of(Cluster& cluster, const std::vector<Plane>& planes, cv::Size image,
                                    const GeometricSegmenterConfig& config);

}  // namespace swoop
