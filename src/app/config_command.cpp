// `swoop config`: the configuration a command would run with, every setting described (config/default.json is
// `swoop config --defaults`).

#include <iostream>

#include "app/command_list.h"
#include "app/commands.h"
#include "app/config_options.h"

namespace swoop::app {

void add_config_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<ConfigOptions>();
  auto defaults = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("config", std::string(summary_of("config")));
  cmd->add_flag("--defaults", *defaults, "the built-in defaults alone (what config/default.json holds)");
  add_config_options(cmd, *o, "the configuration file to read (JSON, comments allowed)");
  cmd->callback([o, defaults, &exit_code] {
    exit_code = run_reporting_errors("config", [&] {
      if (*defaults && (!o->file.empty() || !o->assignments.empty())) {
        throw Error(ErrorCode::invalid_argument, "--defaults takes neither --config nor --set");
      }
      std::cout << described_config(o->load());
    });
  });
}

}  // namespace swoop::app
