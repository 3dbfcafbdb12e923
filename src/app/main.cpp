// swoop-full: every command of swoop but the benchmarks (swoop-bench) and the vision server (swoop-vision);
// `swoop` runs it (front_main.cpp).

#include "app/commands.h"
#include "core/memory.h"

int main(int argc, char** argv) {
  swoop::keep_freed_memory_for_reuse();
  CLI::App app{"swoop: find an object in RGB-D frames, localise it and plan a grasp on it"};
  app.require_subcommand(1);
  int exit_code = 0;
  swoop::app::add_plan_command(app, exit_code);
  swoop::app::add_demo_command(app, exit_code);
  swoop::app::add_camera_command(app, exit_code);
  swoop::app::add_bridge_command(app, exit_code);
  swoop::app::add_record_command(app, exit_code);
  swoop::app::add_eval_command(app, exit_code);
  swoop::app::add_keys_command(app, exit_code);
  swoop::app::add_config_command(app, exit_code);
  CLI11_PARSE(app, argc, argv);
  return exit_code;
}
