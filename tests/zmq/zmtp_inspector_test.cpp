// The ZMTP inspector on hand-written byte streams: what passes, and at which byte a stream that breaks a bound
// is stopped.

#include "zmq/zmtp_inspector.h"

#include <gtest/gtest.h>

#include "support/zmtp_bytes.h"

namespace swoop {
namespace {

using test::Bytes;
using test::zmtp_frame;
using test::zmtp_greeting;
using test::zmtp_ready;
using test::operator+;

const MessageBounds kBounds{3, 1000, 64};
const Bytes kOpening = zmtp_greeting() + zmtp_ready("REQ");

std::size_t passed(const Bytes& stream, const MessageBounds& bounds = kBounds) {
  ZmtpInspector inspector(bounds);
  return inspector.accept(stream);
}

// Fed one byte at a time, as a slow peer sends: the same verdict.
std::size_t passed_bytewise(const Bytes& stream) {
  ZmtpInspector inspector(kBounds);
  for (std::size_t i = 0; i < stream.size(); ++i) {
    if (inspector.accept(std::span(&stream[i], 1)) == 0) return i;
  }
  return stream.size();
}

TEST(ZmtpInspector, MessagesWithinTheBoundsPassWhole) {
  const Bytes stream = kOpening + zmtp_frame(0x01, "") + zmtp_frame(0x01, std::string(300, 'a')) +
                       zmtp_frame(0x00, std::string(600, 'b')) + zmtp_frame(0x00, std::string(900, 'c')) +
                       zmtp_frame(0x04, "\x04PING\x00\x0a");
  EXPECT_EQ(passed(stream), stream.size());
  EXPECT_EQ(passed_bytewise(stream), stream.size());
}

TEST(ZmtpInspector, AMessageOverTheBoundsStopsAtTheLastByteOfTheOffendingHeader) {
  const Bytes three = kOpening + zmtp_frame(0x01, "a") + zmtp_frame(0x01, "b") + zmtp_frame(0x01, "c");
  const Bytes fourth = zmtp_frame(0x00, "d");
  ZmtpInspector inspector(kBounds);
  EXPECT_EQ(inspector.accept(three + fourth), three.size() + 1);  // the size byte of the fourth part is held
  EXPECT_EQ(inspector.violation(), "message of more than 3 parts");
  EXPECT_EQ(inspector.accept(fourth), 0u);  // nothing passes after a violation

  const Bytes first = kOpening + zmtp_frame(0x01, std::string(600, 'a'));
  const Bytes second = zmtp_frame(0x00, std::string(401, 'b'));
  EXPECT_EQ(passed(first + second), first.size() + 8);  // long form: flags and 7 of the 8 size bytes
  EXPECT_EQ(passed_bytewise(first + second), first.size() + 8);
}

TEST(ZmtpInspector, BoundsCountPerMessage) {
  Bytes stream = kOpening;
  for (int i = 0; i < 5; ++i)
    stream = stream + zmtp_frame(0x01, std::string(500, 'a')) + zmtp_frame(0x00, std::string(500, 'b'));
  EXPECT_EQ(passed(stream), stream.size());
}

TEST(ZmtpInspector, WhatIsNotZmtp3WithNullIsStoppedAtItsFirstWrongByte) {
  const Bytes http{'G', 'E', 'T', ' ', '/'};
  EXPECT_EQ(passed(http), 0u);
  EXPECT_EQ(passed(zmtp_greeting("CURVE")), 12u);
  EXPECT_EQ(passed(zmtp_greeting("NULL", 2)), 10u);
  Bytes zmtp1 = zmtp_greeting();
  zmtp1[9] = 0x00;
  EXPECT_EQ(passed(zmtp1), 9u);
}

TEST(ZmtpInspector, BadFramesAreStopped) {
  ZmtpInspector inspector(kBounds);
  const Bytes big_command = zmtp_frame(0x04, std::string(65, 'x'));
  EXPECT_EQ(inspector.accept(kOpening + big_command), kOpening.size() + 1);
  EXPECT_EQ(inspector.violation(), "ZMTP command of 65 bytes (at most 64)");
  EXPECT_EQ(passed(kOpening + zmtp_frame(0x05, "")), kOpening.size());  // a command marked MORE
  EXPECT_EQ(passed(kOpening + zmtp_frame(0x08, "")), kOpening.size());  // an unknown flag
}

TEST(ZmtpInspector, AMessageIsHeldUntilTheBodyOfItsLastPartEnds) {
  ZmtpInspector inspector(kBounds);
  const Bytes last = zmtp_frame(0x00, std::string(300, 'a'));
  inspector.accept(kOpening);
  EXPECT_FALSE(inspector.mid_message());
  inspector.accept(std::span(last).first(100));
  EXPECT_TRUE(inspector.mid_message());
  inspector.accept(std::span(last).subspan(100));
  EXPECT_FALSE(inspector.mid_message());
}

}  // namespace
}  // namespace swoop
