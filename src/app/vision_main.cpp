// swoop-vision: `swoop vision` alone. The only command that serves viewers (Boost.Beast) and ROS 2 topics (Fast
// DDS): in an executable of its own, the others load neither.

#include <algorithm>
#include <string>
#include <vector>

#include "app/commands.h"
#include "core/memory.h"

int main(int argc, char** argv) {
  swoop::keep_freed_memory_for_reuse();
  CLI::App app{"swoop-vision: serve targets to the bridge from the camera's frames (the same as `swoop vision`)"};
  int exit_code = 0;
  swoop::app::add_vision_command(app, exit_code);
  // CLI11 takes the arguments last first: `swoop-vision ARGS` is parsed as `vision ARGS`.
  std::vector<std::string> args(argv + 1, argv + argc);
  args.emplace(args.begin(), "vision");
  std::reverse(args.begin(), args.end());
  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  return exit_code;
}
