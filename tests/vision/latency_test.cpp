#include "vision/latency.h"

#include <gtest/gtest.h>

#include "core/statistics.h"
#include "support/csv.h"
#include "support/test_data.h"

namespace swoop {
namespace {

constexpr std::int64_t kMs = 1'000'000;

FrameTimeline timeline(std::uint64_t sequence, std::int64_t base) {
  // captured, sent +2, received +3, decoded +4, picked +10, segmented +18, planned +20, replied +21 (ms)
  return {
      sequence,        base,           base + 2 * kMs, base + 5 * kMs, base + 9 * kMs, base + 19 * kMs, base + 37 * kMs,
      base + 57 * kMs, base + 78 * kMs};
}

TEST(Latency, StagesAreTheDifferencesOfTheTimestamps) {
  const auto ms = timeline(1, 1000 * kMs).stage_ms();
  const std::array<double, kLatencyStages> want{2, 3, 4, 10, 18, 20, 21, 78};
  for (std::size_t s = 0; s < kLatencyStages; ++s) EXPECT_NEAR(ms[s], want[s], 1e-9) << s;
}

TEST(Latency, AFrameStoppedAtPickupSpendsNothingInSegmentOrPlan) {
  FrameTimeline t = timeline(1, 1000 * kMs);
  FrameTimeline unplanned{t.sequence, t.captured_ns, t.sent_ns, t.received_ns, t.decoded_ns};  // as taken
  unplanned.stop_at_pickup(t.decoded_ns + 6 * kMs);
  const auto ms = unplanned.stage_ms();
  const std::array<double, 6> want{2, 3, 4, 6, 0, 0};  // encode .. plan; unstopped, segment would be minus the epoch
  for (std::size_t s = 0; s < want.size(); ++s) EXPECT_NEAR(ms[s], want[s], 1e-9) << s;
}

TEST(Latency, QuantilesInterpolateBetweenOrderStatistics) {
  EXPECT_DOUBLE_EQ(quantile({4, 1, 3, 2}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile({1, 2, 3, 4, 5}, 0.95), 4.8);
  EXPECT_DOUBLE_EQ(quantile({7}, 0.95), 7.0);
  EXPECT_DOUBLE_EQ(quantile({}, 0.5), 0.0);
}

TEST(Latency, SummaryAndCsvCoverEveryFrame) {
  const std::string csv = (test::temp_dir("latency") / "latency.csv").string();
  LatencyLog log(csv);
  for (std::uint64_t i = 0; i < 20; ++i) log.add(timeline(i, static_cast<std::int64_t>(i) * 100 * kMs));
  EXPECT_DOUBLE_EQ(log.summary()[static_cast<std::size_t>(LatencyStage::total)].p50_ms, 78.0);
  EXPECT_NE(log.summary_text().find("latency over 20 planned frame(s)"), std::string::npos);
  const auto rows = test::read_csv(csv);
  ASSERT_EQ(rows.size(), 20u);
  EXPECT_NEAR(std::stod(rows[3].at("segment_ms")), 18.0, 1e-9);
}

// A long flight: the summary covers the newest window only, so neither memory nor a summary's cost grows with
// the flight. The oldest frames (slow ones here) drop out of it.
TEST(Latency, SummaryCoversTheNewestWindowOfALongFlight) {
  LatencyLog log;
  FrameTimeline slow = timeline(0, 0);
  slow.replied_ns += 1000 * kMs;
  for (std::uint64_t i = 0; i < 5; ++i) log.add(slow);
  for (std::uint64_t i = 0; i < LatencyLog::kWindow; ++i) log.add(timeline(i, 0));
  EXPECT_EQ(log.size(), LatencyLog::kWindow + 5);
  EXPECT_DOUBLE_EQ(log.summary()[static_cast<std::size_t>(LatencyStage::total)].max_ms, 78.0);
  EXPECT_NE(log.summary_text().find("latency over the newest 10000 of 10005 planned frame(s)"), std::string::npos)
      << log.summary_text();
}

}  // namespace
}  // namespace swoop
