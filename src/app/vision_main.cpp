// swoop-vision: `swoop vision` alone. The only command that serves viewers (Boost.Beast) and ROS 2 topics (Fast
// DDS): in an executable of its own, the others load neither.

#include "app/commands.h"

int main(int argc, char** argv) {
  return swoop::app::run_single_command(
      argc, argv, "vision",
      "swoop-vision: serve targets to the bridge from the camera's frames (the same as `swoop vision`)",
      swoop::app::add_vision_command);
}
