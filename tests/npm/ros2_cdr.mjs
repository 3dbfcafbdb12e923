// ROS 2 messages as CDR through the official Foxglove libraries: decodes a
// message swoop wrote, or encodes one for swoop to read, with the ROS 2 Humble
// definitions of @foxglove/rosmsg-msgs-common (vision_msgs, not there, parsed
// by @foxglove/rosmsg from its published .msg files, below).
// Usage: node ros2_cdr.mjs decode TYPE FILE      prints the message as JSON
//        node ros2_cdr.mjs encode TYPE JSON OUT  writes the CDR of the JSON message
//        node ros2_cdr.mjs decode-with DEFINITION FILE
//            the same as decode, with the definitions parsed from a ros2msg text (an MCAP schema's) instead

import { readFileSync, writeFileSync } from "node:fs";
import msgs from "@foxglove/rosmsg-msgs-common";
import { parse } from "@foxglove/rosmsg";
import { MessageReader, MessageWriter } from "@foxglove/rosmsg2-serialization";
import { plain } from "./mcap_support.mjs";

// vision_msgs 4.1 (github.com/ros-perception/vision_msgs, ros2 branch), names made absolute.
const visionMsgs = `
std_msgs/Header header
vision_msgs/Detection3D[] detections
================================================================================
MSG: vision_msgs/Detection3D
std_msgs/Header header
vision_msgs/ObjectHypothesisWithPose[] results
vision_msgs/BoundingBox3D bbox
string id
================================================================================
MSG: vision_msgs/ObjectHypothesisWithPose
vision_msgs/ObjectHypothesis hypothesis
geometry_msgs/PoseWithCovariance pose
================================================================================
MSG: vision_msgs/ObjectHypothesis
string class_id
float64 score
================================================================================
MSG: vision_msgs/BoundingBox3D
geometry_msgs/Pose center
geometry_msgs/Vector3 size
`;

const common = Object.values(msgs.ros2humble);
function definitionsOf(type) {
  if (type === "vision_msgs/msg/Detection3DArray") return [...parse(visionMsgs, { ros2: true, skipTypeFixup: true }), ...common];
  const root = msgs.ros2humble[type.replace("/msg/", "/")];
  if (!root) throw new Error(`no definition of ${type}`);
  return [root, ...common];
}

// uint8[] fields come as arrays of numbers in the JSON.
function typed(value, key) {
  if (key === "data" && Array.isArray(value)) return Uint8Array.from(value);
  if (Array.isArray(value)) return value.map((v) => typed(v));
  if (value && typeof value === "object") return Object.fromEntries(Object.entries(value).map(([k, v]) => [k, typed(v, k)]));
  return value;
}

function reading(definitions, bytes) {
  const reader = new MessageReader(definitions);
  const message = reader.readMessage(bytes);
  // How many bytes the definition did not account for.
  return { message: plain(message), unread: bytes.length - reader.lastReadByteLength() };
}

const [mode, type, file, out] = process.argv.slice(2);
if (mode === "decode") {
  console.log(JSON.stringify(reading(definitionsOf(type), readFileSync(file))));
} else if (mode === "decode-with") {
  console.log(JSON.stringify(reading(parse(readFileSync(type, "utf8"), { ros2: true }), readFileSync(file))));
} else if (mode === "encode") {
  const writer = new MessageWriter(definitionsOf(type));
  writeFileSync(out, writer.writeMessage(typed(JSON.parse(readFileSync(file, "utf8")))));
} else {
  console.error("usage: node ros2_cdr.mjs decode|encode|decode-with TYPE|DEFINITION FILE [OUT]");
  process.exit(2);
}
