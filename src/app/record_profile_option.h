#pragma once
// --record-profile, for every command that writes MCAP.

#include <CLI/CLI.hpp>
#include <string>

namespace swoop::app {

inline void add_record_profile_option(CLI::App* cmd, std::string& profile) {
  cmd->add_option("--record-profile", profile,
                  "the MCAP file's channels: foxglove (Foxglove's schemas and swoop's native frames, for replay) or "
                  "ros2 (profile ros2: CDR with ros2msg schemas, as rosbag2 writes, for ros2 bag play; no replay)")
      ->check(CLI::IsMember({"foxglove", "ros2"}))
      ->capture_default_str();
}

}  // namespace swoop::app
