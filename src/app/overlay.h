#pragma once
// Pictures of a plan for people: the plan drawn on the image, and a coloured cloud.

#include <opencv2/core.hpp>

#include "geometry/camera_intrinsics.h"
#include "grasp/grasp_plan.h"

namespace swoop::app {

// On the colour image (or, without one, a false-colour depth image): the mask
// outline, the projected target, the contacts and the line between them, the status.
cv::Mat draw_overlay(const cv::Mat& color_bgr, const cv::Mat& depth, const cv::Mat& mask, const GraspPlan& plan,
                     const CameraIntrinsics& intrinsics);

// The fused cloud: seen points in their colour (grey without), the half-turn
// copy in blue, slab candidates in red, contacts in green.
PointCloud annotated_cloud(const GraspPlan& plan);

}  // namespace swoop::app
