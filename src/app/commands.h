#pragma once
// The subcommands of `swoop`; each returns its exit status through `exit_code`.

#include <CLI/CLI.hpp>
#include <stdexcept>

#include "core/error.h"

namespace swoop::app {

void add_plan_command(CLI::App& app, int& exit_code);
void add_demo_command(CLI::App& app, int& exit_code);
void add_bench_command(CLI::App& app, int& exit_code);  // swoop-bench's: `swoop bench` runs it
void add_camera_command(CLI::App& app, int& exit_code);
void add_vision_command(CLI::App& app, int& exit_code);
void add_bridge_command(CLI::App& app, int& exit_code);
void add_record_command(CLI::App& app, int& exit_code);
void add_eval_command(CLI::App& app, int& exit_code);
void add_keys_command(CLI::App& app, int& exit_code);
void add_config_command(CLI::App& app, int& exit_code);

// Runs `parse` (a name-to-enum parser), turning its std::invalid_argument into swoop::Error(invalid_argument).
template <class Parse>
auto parse_or_fail(Parse&& parse) {
  try {
    return parse();
  } catch (const std::invalid_argument& e) {
    throw Error(ErrorCode::invalid_argument, e.what());
  }
}

// Runs `body`, turning any error into one line on stderr ("swoop NAME: error: ...") and exit status 2.
int run_reporting_errors(const char* name, const std::function<void()>& body);

// The main of an executable that serves one command (swoop-camera, swoop-vision): `EXE ARGS` runs as
// `swoop NAME ARGS` would.
int run_single_command(int argc, char** argv, const char* name, const std::string& description,
                       void (*add_command)(CLI::App&, int&));

}  // namespace swoop::app
