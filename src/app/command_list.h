#pragma once
// swoop's commands, each with its one-line summary and the executable that serves it. `swoop` itself is a small
// front that loads nothing but the C++ runtime: it prints this list and hands each command to its executable
// (exec, the same process), so that `swoop --help` costs no library loading and every command loads only
// what its executable needs.

#include <array>
#include <string_view>

namespace swoop::app {

struct CommandInfo {
  std::string_view name, summary, executable;
};

inline constexpr std::array<CommandInfo, 10> kCommands{{
    {"plan", "Plan a grasp on one masked RGB-D frame or one object cloud", "swoop-full"},
    {"demo", "Plan a grasp on a built-in synthetic D455 frame (no files needed)", "swoop-full"},
    {"camera", "Stream RGB-D frames to the vision server (the onboard publisher)", "swoop-full"},
    {"vision", "Serve targets to the bridge from the camera's frames", "swoop-vision"},
    {"bridge", "Stand in for the flight-side bridge: send poses, log the replies", "swoop-full"},
    {"record", "Record a native camera stream to a file `swoop camera` replays", "swoop-full"},
    {"eval", "Reproduce the paper's experiments in simulation", "swoop-full"},
    {"keys", "Make a CurveZMQ key pair as ZeroMQ certificate files", "swoop-full"},
    {"config", "Print the configuration (the defaults, or a file with --set over it), each setting described",
     "swoop-full"},
    {"bench", "Time each stage against Open3D, the codecs, the transports and the segmenters", "swoop-bench"},
}};

// The summary of a command in kCommands (empty for another name), for the executables' own help.
constexpr std::string_view summary_of(std::string_view name) {
  for (const CommandInfo& c : kCommands) {
    if (c.name == name) return c.summary;
  }
  return {};
}

}  // namespace swoop::app
