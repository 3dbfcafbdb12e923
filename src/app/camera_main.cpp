// swoop-camera: `swoop camera` alone, for the drone's companion computer. It loads no segmenter, no DNN runtime
// and no planner: only what streams frames.

#include "app/commands.h"

int main(int argc, char** argv) {
  return swoop::app::run_single_command(
      argc, argv, "camera", "swoop-camera: stream RGB-D frames to the vision server (the same as `swoop camera`)",
      swoop::app::add_camera_command);
}
