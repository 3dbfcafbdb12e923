#pragma once
// Every topic and channel name swoop publishes, once: the live view, the
// recordings and the ROS 2 topics share them, so one target has one name
// wherever a user looks for it.

namespace swoop {

// The camera's frames (the live view, recordings).
inline constexpr const char* kColorTopic = "/camera/color/compressed";
inline constexpr const char* kDepthTopic = "/camera/depth/image";
inline constexpr const char* kCalibrationTopic = "/camera/color/camera_info";  // the colour camera's model
inline constexpr const char* kNativeTopic = "/swoop/frame";  // swoop's own frame bytes, for a bit-exact replay
// The same in ROS 2's messages (recordings of the ROS 2 profile), as realsense-ros and image_transport name them.
inline constexpr const char* kRos2ColorTopic = "/camera/color/image_raw/compressed";
inline constexpr const char* kRos2DepthTopic = "/camera/aligned_depth_to_color/image_raw";
// What was planned (the live view, recordings, ROS 2).
// The target the bridge was sent (smoothed, at each reply), and each frame's own estimate of it.
inline constexpr const char* kTargetTopic = "/swoop/target";
inline constexpr const char* kEstimateTopic = "/swoop/estimate";
inline constexpr const char* kPlanTopic = "/swoop/plan";
inline constexpr const char* kStatusTopic = "/swoop/status";
inline constexpr const char* kOverlayTopic = "/swoop/overlay/compressed";
inline constexpr const char* kAnnotationsTopic = "/swoop/overlay/annotations";  // its marks, over the camera image
inline constexpr const char* kCloudTopic = "/swoop/cloud";
inline constexpr const char* kSceneTopic = "/swoop/scene";
inline constexpr const char* kTfTopic = "/tf";
inline constexpr const char* kTfStaticTopic = "/tf_static";  // ROS 2: the mounting, latched
// ROS 2's own shapes of the plan.
inline constexpr const char* kRos2TargetTopic = kTargetTopic;
inline constexpr const char* kRos2EstimateTopic = kEstimateTopic;
inline constexpr const char* kRos2DetectionsTopic = "/swoop/detections";
inline constexpr const char* kRos2ObjectCloudTopic = "/swoop/object_cloud";

}  // namespace swoop
