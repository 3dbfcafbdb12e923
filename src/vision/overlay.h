#pragma once
// Pictures of a plan for people: the plan drawn on the image, and a coloured cloud.

#include <opencv2/core.hpp>

#include "foxglove/foxglove_messages.h"
#include "geometry/camera_intrinsics.h"
#include "grasp/grasp_plan.h"
#include "segmentation/instance.h"

namespace swoop {

// What the overlay marks on the image: every segmented instance's outline with its label, the target mask's
// outline, the projected target, the contacts and the line between them, the status. In the image's pixels as
// Foxglove's image annotations take them (origin: the top-left corner of the top-left pixel).
ImageMarks overlay_marks(const cv::Mat& mask, const GraspPlan& plan, const CameraIntrinsics& intrinsics,
                         const std::vector<Instance>& instances = {});

// Those marks drawn on the colour image (or, without one, a false-colour depth image).
cv::Mat draw_overlay(const cv::Mat& color_bgr, const cv::Mat& depth, const ImageMarks& marks);
cv::Mat draw_overlay(const cv::Mat& color_bgr, const cv::Mat& depth, const cv::Mat& mask, const GraspPlan& plan,
                     const CameraIntrinsics& intrinsics, const std::vector<Instance>& instances = {});

// The fused cloud: seen points in their colour (grey without), the half-turn
// copy in blue, slab candidates in red, contacts in green.
PointCloud annotated_cloud(const GraspPlan& plan);

}  // namespace swoop
