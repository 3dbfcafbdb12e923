#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include "app/commands.h"
#include "core/memory.h"

namespace swoop::app {

int run_reporting_errors(const char* name, const std::function<void()>& body) {
  try {
    body();
    return 0;
  } catch (const Error& e) {
    std::cerr << "swoop " << name << ": error (" << kErrorCodeNames.name(e.code()) << "): " << e.what() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "swoop " << name << ": error: " << e.what() << "\n";
  }
  return 2;
}

int run_single_command(int argc, char** argv, const char* name, const std::string& description,
                       void (*add_command)(CLI::App&, int&)) {
  keep_freed_memory_for_reuse();
  CLI::App app{description};
  int exit_code = 0;
  add_command(app, exit_code);
  // CLI11 takes the arguments last first: `EXE ARGS` is parsed as `NAME ARGS`.
  std::vector<std::string> args(argv + 1, argv + argc);
  args.emplace(args.begin(), name);
  std::reverse(args.begin(), args.end());
  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  return exit_code;
}

}  // namespace swoop::app
