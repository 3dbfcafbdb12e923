#pragma once
// Where swoop's processes meet by default: the original system's ports, on
// loopback only. The bridge and the vision server share the ground station; a
// camera on the drone needs the vision server bound to an address it can reach
// (its Wi-Fi interface's, or tcp://*:5555 for every interface), given explicitly.

namespace swoop {

inline constexpr const char* kDefaultFrameEndpoint = "tcp://127.0.0.1:5555";   // the vision server's frame port
inline constexpr const char* kDefaultBridgeEndpoint = "tcp://127.0.0.1:2222";  // the bridge's REQ
inline constexpr const char* kDefaultViewEndpoint = "127.0.0.1:8765";  // the live view's (Foxglove's own default)

}  // namespace swoop
