#include "bridge/bridge_standin.h"

#include <chrono>
#include <fstream>
#include <iomanip>
#include <ostream>
#include <thread>

#include "core/error.h"
#include "core/stopwatch.h"

namespace swoop {

BridgeStandIn::BridgeStandIn(const BridgeConfig& config, PoseScript script, std::ostream& log)
    : config_(config), script_(std::move(script)), log_(log), client_(config.endpoint, config.reply_timeout) {
  if (!(config.rate_hz > 0.0)) throw Error(ErrorCode::invalid_argument, "the bridge rate must be positive");
  if (config.reply_csv.empty()) return;
  csv_.open(config.reply_csv);
  if (!csv_) throw Error(ErrorCode::unreadable_file, config.reply_csv + ": cannot write");
  csv_ << "request,time_s,pose_x_m,pose_y_m,pose_z_m,pose_roll_rad,pose_pitch_rad,pose_yaw_rad,round_trip_ms,"
          "answer,x_m,y_m,z_m,yaw_deg,label,confidence\n";
}

void BridgeStandIn::exchange(double time_s) {
  const DronePose pose = script_.at(time_s);
  ++counters_.requests;
  const Stopwatch watch;
  std::optional<BridgeReply> reply;
  std::string answer = "unanswered";
  try {
    reply = client_.exchange(pose);
  } catch (const Error& e) {
    ++counters_.malformed;
    answer = "malformed";
    log_ << "bridge: malformed reply (" << to_string(e.code()) << "): " << e.what() << std::endl;
  }
  const double round_trip_ms = watch.elapsed_ms();
  if (reply) {
    answer = reply->is_closing() ? "closing" : reply->is_nothing() ? "nothing" : "target";
    if (reply->is_closing()) counters_.closed = true;
    if (reply->is_nothing()) ++counters_.nothings;
    if (!reply->is_closing() && !reply->is_nothing()) {
      ++counters_.targets;
      counters_.last_target = reply;
    }
  } else if (answer == "unanswered") {
    ++counters_.unanswered;
  }
  if (config_.print_every != 0 && counters_.requests % config_.print_every == 0) {
    log_ << "bridge: #" << counters_.requests << " " << answer << std::fixed << std::setprecision(3);
    if (answer == "target") {
      log_ << " (" << reply->target.metres.x() << ", " << reply->target.metres.y() << ", " << reply->target.metres.z()
           << ") m yaw " << std::setprecision(1) << reply->yaw_deg << " deg " << reply->label;
    }
    log_ << std::setprecision(2) << "  rtt " << round_trip_ms << " ms" << std::endl;
  }
  if (!csv_.is_open()) return;
  csv_ << counters_.requests << "," << std::setprecision(9) << time_s << "," << pose.position_m.x() << ","
       << pose.position_m.y() << "," << pose.position_m.z() << "," << pose.attitude.roll_rad << ","
       << pose.attitude.pitch_rad << "," << pose.attitude.yaw_rad << "," << round_trip_ms << "," << answer;
  if (reply) {
    csv_ << "," << reply->target.metres.x() << "," << reply->target.metres.y() << "," << reply->target.metres.z() << ","
         << reply->yaw_deg << "," << reply->label << "," << reply->confidence << "\n";
  } else {
    csv_ << ",,,,,,\n";
  }
  csv_.flush();
}

void BridgeStandIn::run(const std::atomic<bool>& stop) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / config_.rate_hz));
  auto next = start;
  while (!stop && !counters_.closed && (config_.max_requests == 0 || counters_.requests < config_.max_requests)) {
    std::this_thread::sleep_until(next);
    next = std::max(next + period, Clock::now());
    exchange(std::chrono::duration<double>(Clock::now() - start).count());
  }
  log_ << "bridge: " << counters_.requests << " requests, " << counters_.targets << " targets, " << counters_.nothings
       << " nothing, " << counters_.unanswered << " unanswered" << (counters_.closed ? ", vision closed" : "")
       << std::endl;
}

}  // namespace swoop
