#pragma once
// What a viewer is shown of one planned frame beyond the camera's images, in
// Foxglove's schemas (foxglove/foxglove_messages.h): the live view publishes these
// and the run recorder writes them, so a file and a socket show the same.
//   overlay     /swoop/overlay/compressed  masks, labels, contacts and target drawn on the frame (JPEG)
//   cloud       /swoop/cloud               the object cloud in "world" (overlay.h's colours)
//   scene       /swoop/scene               in "world": target, contact pair, gripper opening, support plane
//   transforms  /tf                        world -> body; body -> camera when the mounting is a rotation

#include <array>
#include <optional>

#include "foxglove/foxglove_messages.h"
#include "geometry/mounting.h"
#include "vision/perception.h"
#include "vision/reply.h"
#include "wire/frame_message.h"

namespace swoop {

// The overlay drawn, and its marks apart (Foxglove's image panel toggles them over /camera/color/compressed).
enum class ViewChannel { overlay, annotations, cloud, scene, transforms };
inline constexpr std::array<ViewChannel, 5> kViewChannels{
    ViewChannel::overlay, ViewChannel::annotations, ViewChannel::cloud, ViewChannel::scene, ViewChannel::transforms};
const char* topic_of(ViewChannel channel);
FoxgloveType type_of(ViewChannel channel);

struct ViewSettings {
  CameraMounting mounting;
  PoseConvention pose_convention;
  int overlay_jpeg_quality = 80;
};

// world -> body from the pose, when the pose convention makes it a rotation.
std::optional<NamedTransform> world_body_transform(const DronePose& pose, const ViewSettings& settings);
// body -> camera, the mounting, when it is a rotation (the original's axis map is a reflection, which no
// quaternion can say). It never changes: ROS 2 has it on /tf_static.
std::optional<NamedTransform> body_camera_transform(const ViewSettings& settings);
// Both, as Foxglove's /tf carries them with every frame.
std::vector<NamedTransform> world_transforms(const DronePose& pose, const ViewSettings& settings);
// The object cloud (overlay.h's annotated_cloud) in the world frame, placed with the pose it was planned with.
PointCloud object_cloud_in_world(const FramePerception& perception, const DronePose& pose,
                                 const ViewSettings& settings);

// One planned frame as the viewers see it: each channel's message, stamped with its capture, or nothing when it
// has none (a frame that was not segmented (no pose for it, or too old) has no overlay, annotations or transforms;
// one without a target, no cloud; the scene of a frame without a target is empty, so that the last target goes).
// The overlay's marks are made once, for both the picture and the annotations. Holds references: use it at once.
class FrameView {
 public:
  FrameView(const DecodedFrame& frame, const PlannedFrame& planned, const std::optional<FramePerception>& perception,
            const ViewSettings& settings)
      : frame_(frame), planned_(planned), perception_(perception), settings_(settings) {}
  std::optional<MessageBytes> message(ViewChannel channel);
  // The overlay picture (overlay.h) as JPEG; the frame must have been perceived.
  std::vector<std::uint8_t> overlay_jpeg();

 private:
  const ImageMarks& marks();

  const DecodedFrame& frame_;
  const PlannedFrame& planned_;
  const std::optional<FramePerception>& perception_;
  const ViewSettings& settings_;
  std::optional<ImageMarks> marks_;
};

}  // namespace swoop
