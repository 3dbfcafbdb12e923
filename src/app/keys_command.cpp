// `swoop keys NAME`: a CurveZMQ key pair in ZeroMQ's certificate files, NAME.key (public, for the peers) and
// NAME.key_secret (owner-only).

#include <filesystem>
#include <iostream>

#include "app/command_list.h"
#include "app/commands.h"
#include "curve/curve_certificate.h"

namespace swoop::app {

namespace {

struct KeysOptions {
  std::string name, dir = ".";
  bool force = false;
};

void run_keys(const KeysOptions& o) {
  const std::filesystem::path secret = std::filesystem::path(o.dir) / (o.name + ".key_secret");
  if (std::filesystem::exists(secret) && !o.force) {
    throw Error(ErrorCode::invalid_argument, secret.string() + " exists; --force replaces it (and its key)");
  }
  std::filesystem::create_directories(o.dir);
  const CurveKeys keys = generate_curve_keys();
  const auto [public_path, secret_path] = write_curve_certificates(o.dir, o.name, keys);
  std::cout << "keys: public " << public_path << " (give it to the peers), secret " << secret_path
            << " (keep it here)\nkeys: public key " << keys.public_key << std::endl;
}

}  // namespace

void add_keys_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<KeysOptions>();
  CLI::App* cmd = app.add_subcommand("keys", std::string(summary_of("keys")));
  cmd->add_option("name", o->name, "the certificates' name: NAME.key and NAME.key_secret")->required();
  cmd->add_option("--dir", o->dir, "where to write them")->capture_default_str();
  cmd->add_flag("--force", o->force, "replace an existing pair");
  cmd->callback([o, &exit_code] { exit_code = run_reporting_errors("keys", [&] { run_keys(*o); }); });
}

}  // namespace swoop::app
