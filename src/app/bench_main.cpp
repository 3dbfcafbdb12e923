// swoop-bench: the benchmarks of `swoop bench`, apart because they link Open3D (the yardstick) and the swoop
// executable should not load it.

#include "app/commands.h"
#include "core/memory.h"

int main(int argc, char** argv) {
  swoop::keep_freed_memory_for_reuse();
  CLI::App app{"swoop-bench: swoop side by side with Open3D and the original system's codecs and protocols"};
  app.require_subcommand(1);
  int exit_code = 0;
  swoop::app::add_bench_command(app, exit_code);
  CLI11_PARSE(app, argc, argv);
  return exit_code;
}
