#include "rosmsg/message_definitions.h"

#include <algorithm>
#include <map>
#include <string_view>
#include <vector>

#include "core/error.h"

namespace swoop::ros2 {

namespace {

struct Definition {
  std::string_view fields;
  std::vector<std::string_view> uses;  // pkg/Type of each complex field's type
};

// Field for field as the published .msg files (comments left out; constants and defaults kept).
const std::map<std::string_view, Definition>& definitions() {
  static const std::map<std::string_view, Definition> all{
      {"builtin_interfaces/Time", {"int32 sec\nuint32 nanosec\n", {}}},
      {"std_msgs/Header", {"builtin_interfaces/Time stamp\nstring frame_id\n", {"builtin_interfaces/Time"}}},
      {"geometry_msgs/Point", {"float64 x\nfloat64 y\nfloat64 z\n", {}}},
      {"geometry_msgs/Vector3", {"float64 x\nfloat64 y\nfloat64 z\n", {}}},
      {"geometry_msgs/Quaternion", {"float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n", {}}},
      {"geometry_msgs/Pose",
       {"Point position\nQuaternion orientation\n", {"geometry_msgs/Point", "geometry_msgs/Quaternion"}}},
      {"geometry_msgs/PoseStamped", {"std_msgs/Header header\nPose pose\n", {"std_msgs/Header", "geometry_msgs/Pose"}}},
      {"geometry_msgs/PoseWithCovariance", {"Pose pose\nfloat64[36] covariance\n", {"geometry_msgs/Pose"}}},
      {"geometry_msgs/Transform",
       {"Vector3 translation\nQuaternion rotation\n", {"geometry_msgs/Vector3", "geometry_msgs/Quaternion"}}},
      {"geometry_msgs/TransformStamped",
       {"std_msgs/Header header\nstring child_frame_id\nTransform transform\n",
        {"std_msgs/Header", "geometry_msgs/Transform"}}},
      {"sensor_msgs/Image",
       {"std_msgs/Header header\nuint32 height\nuint32 width\nstring encoding\nuint8 is_bigendian\nuint32 step\n"
        "uint8[] data\n",
        {"std_msgs/Header"}}},
      {"sensor_msgs/CompressedImage", {"std_msgs/Header header\nstring format\nuint8[] data\n", {"std_msgs/Header"}}},
      {"sensor_msgs/RegionOfInterest",
       {"uint32 x_offset\nuint32 y_offset\nuint32 height\nuint32 width\nbool do_rectify\n", {}}},
      {"sensor_msgs/CameraInfo",
       {"std_msgs/Header header\nuint32 height\nuint32 width\nstring distortion_model\nfloat64[] d\nfloat64[9] k\n"
        "float64[9] r\nfloat64[12] p\nuint32 binning_x\nuint32 binning_y\nRegionOfInterest roi\n",
        {"std_msgs/Header", "sensor_msgs/RegionOfInterest"}}},
      {"sensor_msgs/PointField",
       {"uint8 INT8    = 1\nuint8 UINT8   = 2\nuint8 INT16   = 3\nuint8 UINT16  = 4\nuint8 INT32   = 5\n"
        "uint8 UINT32  = 6\nuint8 FLOAT32 = 7\nuint8 FLOAT64 = 8\n\nstring name\nuint32 offset\nuint8 datatype\n"
        "uint32 count\n",
        {}}},
      {"sensor_msgs/PointCloud2",
       {"std_msgs/Header header\nuint32 height\nuint32 width\nPointField[] fields\nbool is_bigendian\n"
        "uint32 point_step\nuint32 row_step\nuint8[] data\nbool is_dense\n",
        {"std_msgs/Header", "sensor_msgs/PointField"}}},
      {"tf2_msgs/TFMessage", {"geometry_msgs/TransformStamped[] transforms\n", {"geometry_msgs/TransformStamped"}}},
      {"vision_msgs/ObjectHypothesis", {"string class_id\nfloat64 score\n", {}}},
      {"vision_msgs/ObjectHypothesisWithPose",
       {"ObjectHypothesis hypothesis\ngeometry_msgs/PoseWithCovariance pose\n",
        {"vision_msgs/ObjectHypothesis", "geometry_msgs/PoseWithCovariance"}}},
      {"vision_msgs/BoundingBox3D",
       {"geometry_msgs/Pose center\ngeometry_msgs/Vector3 size\n", {"geometry_msgs/Pose", "geometry_msgs/Vector3"}}},
      {"vision_msgs/Detection3D",
       {"std_msgs/Header header\nObjectHypothesisWithPose[] results\nBoundingBox3D bbox\nstring id\n",
        {"std_msgs/Header", "vision_msgs/ObjectHypothesisWithPose", "vision_msgs/BoundingBox3D"}}},
      {"vision_msgs/Detection3DArray",
       {"std_msgs/Header header\nDetection3D[] detections\n", {"std_msgs/Header", "vision_msgs/Detection3D"}}},
  };
  return all;
}

// Depth first, each type once, as rosbag2 lists them.
void add_uses(std::string_view type, std::vector<std::string_view>& listed) {
  for (std::string_view used : definitions().at(type).uses) {
    if (std::find(listed.begin(), listed.end(), used) != listed.end()) continue;
    listed.push_back(used);
    add_uses(used, listed);
  }
}

}  // namespace

std::string message_definition(const RosType& type) {
  std::string name(type.ros_name);  // pkg/msg/Type -> pkg/Type
  if (const auto msg = name.find("/msg/"); msg != std::string::npos) name.erase(msg, 4);
  const auto found = definitions().find(name);
  if (found == definitions().end()) {
    throw Error(ErrorCode::invalid_argument, std::string("no ROS 2 message definition of ") + type.ros_name);
  }
  std::string text(found->second.fields);
  std::vector<std::string_view> listed{found->first};
  add_uses(found->first, listed);
  for (std::size_t i = 1; i < listed.size(); ++i) {
    text += std::string(80, '=') + "\nMSG: " + std::string(listed[i]) + "\n" +
            std::string(definitions().at(listed[i]).fields);
  }
  return text;
}

}  // namespace swoop::ros2
