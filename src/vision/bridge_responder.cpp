#include "vision/bridge_responder.h"

#include <iomanip>
#include <sstream>

namespace swoop {

BridgeResponder::BridgeResponder(const ServingConfig& serving, SharedPoses& poses, LatestSlot<PlannedFrame>& plans,
                                 LatencyLog& latency, ReplyLog& replies,
                                 const std::vector<std::unique_ptr<PlanObserver>>& observers, ServerLog& log,
                                 bool print_every_reply, Send send)
    : serving_(serving),
      policy_(freshness_of(serving), serving.workspace, serving.smoothing),
      poses_(poses),
      plans_(plans),
      latency_(latency),
      replies_(replies),
      observers_(observers),
      log_(log),
      print_every_reply_(print_every_reply),
      send_(std::move(send)) {}

void BridgeResponder::serve(const PoseRequest& request) {
  log_.count([](VisionCounters& c) { ++c.poses; });
  if (auto why = serving_.workspace.refuses(request.pose)) {
    log_.count([](VisionCounters& c) { ++c.poses_refused; });
    Reply nothing;
    nothing.pose = request.pose;
    nothing.reason = *why;
    send(nothing);  // answered, never used: not in the pose history, no plan placed with it
    say_nothing(nothing);
    return;
  }
  poses_.add(request.pose, request.received.steady_ns);
  std::optional<PlannedFrame> plan = plans_.take();
  const Reply r = policy_.answer(plan, request.pose, steady_ns());
  send(r);
  if (plan) {
    plan->timeline.replied_ns = now_ns();
    latency_.add(plan->timeline);
  }
  if (print_every_reply_) {
    print(r);
  } else if (r.kind == ReplyKind::nothing && !r.reason.empty()) {
    say_nothing(r);
  }
}

void BridgeResponder::close(const PoseRequest& request) {
  Reply r;
  r.kind = ReplyKind::closing;
  r.pose = request.pose;
  send(r);
  log_.say("vision: sent closing to the bridge\n");
}

void BridgeResponder::send(Reply r) {
  send_(encode(r));
  r.sent_ns = now_ns();
  replies_.add(r, r.sent_ns);
  for (const auto& o : observers_) o->note_reply(r);
  log_.count([&](VisionCounters& c) {
    c.targets += r.kind == ReplyKind::target;
    c.repeats += r.kind == ReplyKind::repeat;
    c.nothings += r.kind == ReplyKind::nothing;
    c.closing_sent = c.closing_sent || r.kind == ReplyKind::closing;
  });
}

void BridgeResponder::say_nothing(const Reply& r) {
  std::string kind = r.reason;  // the reason without its numbers (ages, frame numbers)
  std::erase_if(kind, [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; });
  std::uint64_t unsaid = 0;
  const bool say = repeated_.should_say(kind, RepeatedLines::Clock::now(), unsaid);
  if (unsaid > 0) log_.say("vision: ", unsaid, " more repl(ies) like that\n");
  if (say) print(r);
}

void BridgeResponder::print(const Reply& r) {
  std::ostringstream line;
  line << "vision: frame " << r.frame_sequence << " " << kReplyKindNames.name(r.kind);
  if (r.sent) {
    line << std::fixed << std::setprecision(3) << " world (" << r.sent->metres.x() << ", " << r.sent->metres.y() << ", "
         << r.sent->metres.z() << ") m, yaw " << std::setprecision(1) << r.yaw_deg << " deg, " << r.label;
  }
  if (!r.reason.empty()) line << " (" << r.reason << ")";
  log_.say(line.str(), "\n");
}

}  // namespace swoop
