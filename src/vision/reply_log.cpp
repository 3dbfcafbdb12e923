#include "vision/reply_log.h"

#include <iomanip>

#include "core/error.h"

namespace swoop {

ReplyLog::ReplyLog(const std::string& path) {
  if (path.empty()) return;
  out_.open(path);
  if (!out_) throw Error(ErrorCode::unreadable_file, path + ": cannot write");
  out_ << "replied_ns,kind,frame_sequence,frame_captured_ns,pose_x_m,pose_y_m,pose_z_m,pose_roll_rad,"
          "pose_pitch_rad,pose_yaw_rad,raw_x_m,raw_y_m,raw_z_m,sent_x_m,sent_y_m,sent_z_m,yaw_deg,label,"
          "confidence,reason\n";
}

void ReplyLog::add(const Reply& r, std::int64_t replied_wall_ns) {
  if (!out_.is_open()) return;
  const DronePose& p = r.pose;
  out_ << replied_wall_ns << "," << kReplyKindNames.name(r.kind) << "," << r.frame_sequence << ","
       << r.frame_reference_ns << std::setprecision(17);
  for (int i = 0; i < 3; ++i) out_ << "," << p.position_m[i];
  out_ << "," << p.attitude.roll_rad << "," << p.attitude.pitch_rad << "," << p.attitude.yaw_rad;
  put(r.raw);
  put(r.sent);
  out_ << "," << r.yaw_deg << "," << r.label << "," << r.confidence << ",\"" << r.reason << "\"\n";
  out_.flush();
}

void ReplyLog::put(const std::optional<Position<WorldFrame>>& p) {
  for (int i = 0; i < 3; ++i) {
    out_ << ",";
    if (p) out_ << p->metres[i];
  }
}

}  // namespace swoop
