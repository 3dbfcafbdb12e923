// `swoop bench` runs the sibling executable swoop-bench: the benchmarks time swoop side by side with Open3D,
// whose hundred-odd shared libraries no other command should load.

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "app/commands.h"

namespace swoop::app {

namespace {

[[noreturn]] void run_swoop_bench(const std::vector<std::string>& args) {
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe").parent_path() / "swoop-bench";
  std::vector<std::string> words{"swoop-bench", "bench"};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  ::execv(exe.c_str(), argv.data());
  throw Error(ErrorCode::file_not_found, "cannot run " + exe.string() + ": " + std::strerror(errno));
}

}  // namespace

void add_bench_command(CLI::App& app, int& exit_code) {
  CLI::App* cmd = app.add_subcommand(
      "bench", "Time each stage against Open3D, the codecs, the transports and the segmenters (swoop-bench)");
  cmd->prefix_command();
  cmd->set_help_flag();  // `swoop bench --help` is swoop-bench's
  cmd->callback(
      [cmd, &exit_code] { exit_code = run_reporting_errors("bench", [&] { run_swoop_bench(cmd->remaining()); }); });
}

}  // namespace swoop::app
