// A stamp from the wall clock put on the steady clock: hand-computed cases.

#include "core/clock.h"

#include <gtest/gtest.h>

namespace swoop {
namespace {

TEST(Instant, AWallStampKeepsItsDistanceOnTheSteadyClock) {
  const Instant receipt{1'700'000'000'250'000'000, 5'000'000'000};         // wall 1.7e9 s + 0.25 s; steady 5 s
  EXPECT_EQ(receipt.steady_of(1'700'000'000'200'000'000), 4'950'000'000);  // captured 50 ms before receipt
  EXPECT_EQ(receipt.steady_of(1'700'000'000'250'000'000), 5'000'000'000);  // the receipt itself
  EXPECT_EQ(receipt.steady_of(1'700'000'000'300'000'000), 5'050'000'000);  // a stamp 50 ms ahead stays ahead
}

TEST(Instant, NowReadsBothClocks) {
  const Instant a = Instant::now();
  const Instant b = Instant::now();
  EXPECT_GT(a.wall_ns, 1'600'000'000'000'000'000);  // after 2020
  EXPECT_GE(b.steady_ns, a.steady_ns);              // the steady clock never goes back
}

}  // namespace
}  // namespace swoop
