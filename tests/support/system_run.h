#pragma once
// One run of the three processes for the end-to-end tests: its ports, its CURVE
// keys (or plain text, as with the original peers), the real executables started
// with them, and its reply CSV read back.

#include <Eigen/Core>
#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "curve/curve_certificate.h"
#include "curve/link_security.h"
#include "support/csv.h"
#include "support/process.h"
#include "support/test_data.h"

namespace swoop::test {

// Every target the bridge was sent (new and repeated, as sent: smoothed), by the reply CSV's `key` column
// (frame_sequence, frame_captured_ns).
inline std::map<std::string, std::vector<Eigen::Vector3d>> targets_sent_by(const std::vector<CsvRow>& replies,
                                                                           const std::string& key) {
  std::map<std::string, std::vector<Eigen::Vector3d>> out;
  for (const auto& r : replies) {
    if (r.at("kind") != "target" && r.at("kind") != "repeat") continue;
    out[r.at(key)].emplace_back(std::stod(r.at("sent_x_m")), std::stod(r.at("sent_y_m")), std::stod(r.at("sent_z_m")));
  }
  return out;
}

// Whether `shown` is one of the targets sent under `key`; nullopt when none was sent under it (a frame the bridge
// was not answered about in time).
inline std::optional<bool> is_a_target_sent(const std::map<std::string, std::vector<Eigen::Vector3d>>& sent,
                                            const std::string& key, const Eigen::Vector3d& shown) {
  const auto found = sent.find(key);
  if (found == sent.end()) return std::nullopt;
  return std::any_of(found->second.begin(), found->second.end(),
                     [&](const Eigen::Vector3d& s) { return (s - shown).norm() < 1e-9; });
}

inline std::vector<std::string> operator+(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// How the processes of a run talk: CURVE on every link (the vision server admits the camera's and the bridge's
// keys), or plain text as with the original peers.
enum class Links { curve, plain };

// Ports, keys and files of one system run.
struct System {
  std::filesystem::path dir;
  Links links;
  int frame_port = free_port();
  int bridge_port = free_port();
  // Where the camera sends frames and vision reaches the bridge: those ports, unless a test puts a proxy between.
  int camera_sends_to = frame_port;
  int vision_reaches_bridge_at = bridge_port;

  explicit System(const std::string& name, Links l = Links::curve) : dir(temp_dir(name)), links(l) {
    if (links == Links::plain) return;
    std::filesystem::create_directories(dir / "keys" / "clients");
    for (const char* owner : {"vision", "camera", "bridge", "stranger", "impostor"}) {
      write_curve_certificates((dir / "keys").string(), owner, generate_curve_keys());
    }
    for (const char* client : {"camera.key", "bridge.key"}) {
      std::filesystem::copy_file(dir / "keys" / client, dir / "keys" / "clients" / client);
    }
  }

  std::string key(const std::string& file) const { return (dir / "keys" / file).string(); }
  // The flags of a CURVE client (camera, bridge) that holds `who`'s secret and trusts the vision server's key.
  std::vector<std::string> client_keys(const std::string& who = "camera") const {
    if (links == Links::plain) return {};
    return {"--curve-key", key(who + ".key_secret"), "--curve-server", key("vision.key")};
  }
  std::vector<std::string> server_keys(const std::string& who = "vision") const {
    if (links == Links::plain) return {};
    return {"--curve-key", key(who + ".key_secret"), "--curve-clients", key("clients")};
  }
  LinkSecurity camera_security() const {
    if (links == Links::plain) return PlainText{};
    return curve_client_from_files(key("camera.key_secret"), key("vision.key"));
  }

  std::unique_ptr<Process> start(const std::string& log, std::vector<std::string> args,
                                 const std::vector<std::string>& env = {}) const {
    return std::make_unique<Process>(SWOOP_EXE, std::move(args), dir / log, env);
  }
  std::unique_ptr<Process> bridge(const std::string& csv, std::vector<std::string> extra = {}) const {
    const std::vector<std::string> args{"bridge", "--bind", loopback(bridge_port), "--rate", "20", "--timeout-ms",
                                        "500",    "--csv",  (dir / csv).string(),  "--quiet"};
    return start(csv + ".log", args + client_keys("bridge") + extra);
  }
  std::unique_ptr<Process> vision(const std::string& csv, std::vector<std::string> extra = {},
                                  const std::string& who = "vision", const std::vector<std::string>& env = {}) const {
    return vision_run_by({SWOOP_EXE, "vision"}, csv, std::move(extra), who, env);
  }
  // The vision server as `program` runs it: `swoop vision`, `swoop-vision`, or an emulator and the executable.
  std::unique_ptr<Process> vision_run_by(const std::vector<std::string>& program, const std::string& csv,
                                         std::vector<std::string> extra = {}, const std::string& who = "vision",
                                         const std::vector<std::string>& env = {}) const {
    const std::vector<std::string> args{
        "--endpoint",  loopback(frame_port), "--bridge",        loopback(vision_reaches_bridge_at),
        "--reply-csv", (dir / csv).string(), "--summary-every", "0"};
    const std::vector<std::string> rest(program.begin() + 1, program.end());
    return std::make_unique<Process>(program.front(), rest + args + server_keys(who) + extra, dir / (csv + ".log"),
                                     env);
  }
  std::unique_ptr<Process> camera(const std::string& log, std::vector<std::string> extra = {},
                                  const std::string& fps = "15", const std::string& who = "camera") const {
    // The drone's own executable; `swoop camera` is the same command (CamerasWithoutAnAdmittedKeyGetNoFrameIn).
    return camera_run_by({SWOOP_CAMERA_EXE}, log, std::move(extra), fps, who);
  }
  // The camera as `program` (its first word: the executable, or an emulator and the executable) runs it.
  std::unique_ptr<Process> camera_run_by(const std::vector<std::string>& program, const std::string& log,
                                         std::vector<std::string> extra = {}, const std::string& fps = "15",
                                         const std::string& who = "camera") const {
    const std::vector<std::string> args{"--endpoint", loopback(camera_sends_to), "--fps", fps, "--timeout-ms", "300"};
    const std::vector<std::string> rest(program.begin() + 1, program.end());
    return std::make_unique<Process>(program.front(), rest + args + client_keys(who) + extra, dir / log);
  }
  std::vector<CsvRow> rows(const std::string& csv) const { return read_csv(dir / csv); }
  // Waits until a row of the reply CSV gives a reason that contains `text`.
  bool reason_appears(const std::string& csv, const std::string& text, double seconds = 15.0) const {
    return eventually(
        [&] {
          const auto all = rows(csv);
          return std::any_of(all.begin(), all.end(),
                             [&](const CsvRow& r) { return r.at("reason").find(text) != std::string::npos; });
        },
        seconds);
  }
  std::size_t count(const std::string& csv, const std::string& column, const std::string& value) const {
    return count_rows(rows(csv), column, value);
  }
  // Waits until the CSV holds `n` more rows with column == value than it had when called.
  bool more(const std::string& csv, const std::string& column, const std::string& value, std::size_t n,
            double seconds = 15.0) const {
    const std::size_t before = count(csv, column, value);
    return eventually([&] { return count(csv, column, value) >= before + n; }, seconds);
  }
};

}  // namespace swoop::test
