#include "zmq/gate_codec.h"

namespace swoop {

namespace {

class PassThrough : public GateCodec {
 public:
  PassThrough(const MessageBounds& bounds, ZmtpMechanism mechanism) : inspector_(bounds, mechanism) {}
  bool from_outside(std::span<const std::uint8_t> bytes) override {
    const std::size_t allowed = inspector_.accept(bytes);
    to_inside.append(bytes.first(allowed));
    return allowed == bytes.size();
  }
  bool from_inside(std::span<const std::uint8_t> bytes) override {
    to_outside.append(bytes);
    return true;
  }
  bool mid_message() const override { return inspector_.mid_message(); }
  const std::string& violation() const override { return inspector_.violation(); }

 private:
  ZmtpInspector inspector_;
};

}  // namespace

std::unique_ptr<GateCodec> pass_through(const MessageBounds& bounds, ZmtpMechanism mechanism) {
  return std::make_unique<PassThrough>(bounds, mechanism);
}

}  // namespace swoop
