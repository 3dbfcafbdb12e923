// swoop: marker-less object localisation and grasp planning for a swooping drone. This front lists the commands
// and runs each one's executable in its place (command_list.h).

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>

#include "app/command_list.h"

namespace {

void print_usage(std::ostream& out) {
  out << "swoop: find an object in RGB-D frames, localise it and plan a grasp on it\n"
         "Usage: swoop COMMAND [OPTIONS]   (swoop COMMAND --help for its options)\n\nCommands:\n";
  for (const auto& c : swoop::app::kCommands) {
    out << "  " << c.name << std::string(10 - c.name.size(), ' ') << c.summary << "\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::string first = argc > 1 ? argv[1] : "";
  if (first == "--help" || first == "-h") {
    print_usage(std::cout);
    return 0;
  }
  for (const auto& c : swoop::app::kCommands) {
    if (c.name != first) continue;
    std::error_code error;
    const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
    const std::filesystem::path exe = self.parent_path() / std::string(c.executable);
    ::execv(exe.c_str(), argv);  // the same arguments, program name included: its usage lines say "swoop"
    std::cerr << "swoop " << first << ": error (file_not_found): cannot run " << exe.string() << ": "
              << std::strerror(errno) << "\n";
    return 2;
  }
  if (first.empty()) {
    print_usage(std::cerr);
  } else {
    std::cerr << "swoop: error: no command '" << first << "' (swoop --help lists them)\n";
  }
  return 2;
}
