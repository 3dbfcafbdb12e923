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
    : config_(config),
      script_(std::move(script)),
      log_(log),
      client_(config.endpoint, config.reply_timeout, config.security) {
  if (!(config.rate_hz > 0.0)) throw Error(ErrorCode::invalid_argument, "the bridge rate must be positive");
  if (config.reply_csv.empty()) return;
  csv_.open(config.reply_csv);
  if (!csv_) throw Error(ErrorCode::unreadable_file, config.reply_csv + ": cannot write");
  csv_ << "request,time_s,pose_x_m,pose_y_m,pose_z_m,pose_roll_rad,pose_pitch_rad,pose_yaw_rad,round_trip_ms,"
          "answer,x_m,y_m,z_m,yaw_deg,label,confidence\n";
}

// One exchange as the bridge saw it.
struct Exchange {
  double time_s = 0.0;
  DronePose pose;
  std::optional<BridgeReply> reply;
  BridgeAnswer answer = BridgeAnswer::unanswered;
  double round_trip_ms = 0.0;
};

void BridgeStandIn::exchange(double time_s) {
  Exchange x;
  x.time_s = time_s;
  x.pose = script_.at(time_s);
  ++counters_.requests;
  const Stopwatch watch;
  try {
    x.reply = client_.exchange(x.pose);
  } catch (const Error& e) {
    x.answer = BridgeAnswer::malformed;
    log_ << "bridge: malformed reply (" << kErrorCodeNames.name(e.code()) << "): " << e.what() << std::endl;
  }
  x.round_trip_ms = watch.elapsed_ms();
  if (x.reply) {
    x.answer = x.reply->is_closing()   ? BridgeAnswer::closing
               : x.reply->is_nothing() ? BridgeAnswer::nothing
                                       : BridgeAnswer::target;
  }
  count(x);
  if (config_.print_every != 0 && counters_.requests % config_.print_every == 0) print(x);
  if (csv_.is_open()) write_row(x);
}

void BridgeStandIn::count(const Exchange& x) {
  counters_.malformed += x.answer == BridgeAnswer::malformed;
  counters_.unanswered += x.answer == BridgeAnswer::unanswered;
  counters_.nothings += x.answer == BridgeAnswer::nothing;
  counters_.closed = counters_.closed || x.answer == BridgeAnswer::closing;
  if (x.answer == BridgeAnswer::target) {
    ++counters_.targets;
    counters_.last_target = x.reply;
  }
}

void BridgeStandIn::print(const Exchange& x) const {
  log_ << "bridge: #" << counters_.requests << " " << kBridgeAnswerNames.name(x.answer) << std::fixed
       << std::setprecision(3);
  if (x.answer == BridgeAnswer::target) {
    const Eigen::Vector3d& t = x.reply->target.metres;
    log_ << " (" << t.x() << ", " << t.y() << ", " << t.z() << ") m yaw " << std::setprecision(1) << x.reply->yaw_deg
         << " deg " << x.reply->label;
  }
  log_ << std::setprecision(2) << "  rtt " << x.round_trip_ms << " ms" << std::endl;
}

void BridgeStandIn::write_row(const Exchange& x) {
  const DronePose& p = x.pose;
  csv_ << counters_.requests << "," << std::setprecision(9) << x.time_s << "," << p.position_m.x() << ","
       << p.position_m.y() << "," << p.position_m.z() << "," << p.attitude.roll_rad << "," << p.attitude.pitch_rad
       << "," << p.attitude.yaw_rad << "," << x.round_trip_ms << "," << kBridgeAnswerNames.name(x.answer);
  if (x.reply) {
    const Eigen::Vector3d& t = x.reply->target.metres;
    csv_ << "," << t.x() << "," << t.y() << "," << t.z() << "," << x.reply->yaw_deg << "," << x.reply->label << ","
         << x.reply->confidence << "\n";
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
