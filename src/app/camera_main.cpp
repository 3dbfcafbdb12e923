// swoop-camera: `swoop camera` alone, for the drone's companion computer. It loads no segmenter, no DNN runtime
// and no planner: only what streams frames.

#include <algorithm>
#include <string>
#include <vector>

#include "app/commands.h"
#include "core/memory.h"

int main(int argc, char** argv) {
  swoop::keep_freed_memory_for_reuse();
  CLI::App app{"swoop-camera: stream RGB-D frames to the vision server (the same as `swoop camera`)"};
  int exit_code = 0;
  swoop::app::add_camera_command(app, exit_code);
  // CLI11 takes the arguments last first: `swoop-camera ARGS` is parsed as `camera ARGS`.
  std::vector<std::string> args(argv + 1, argv + argc);
  args.emplace(args.begin(), "camera");
  std::reverse(args.begin(), args.end());
  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  return exit_code;
}
