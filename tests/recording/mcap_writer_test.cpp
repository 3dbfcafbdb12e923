// Our MCAP files as the official readers (@mcap/core, npm) see them: the indexed
// reader (summary, chunk and message indexes, footer CRC) and the stream reader
// (every record, chunk CRCs) must both accept the file and find exactly what was
// written, in order.

#include "recording/mcap_writer.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "support/npm_tools.h"
#include "support/test_data.h"

namespace swoop {
namespace {

struct Written {
  std::uint16_t channel;
  std::uint32_t sequence;
  std::uint64_t log_ns, publish_ns;
  std::vector<std::uint8_t> data;
};

// [channel, sequence, log time, publish time, size, byte sum mod 65521], as mcap_check.mjs prints them.
nlohmann::json described(const Written& w) {
  std::uint64_t sum = 0;
  for (std::uint8_t b : w.data) sum = (sum + b) % 65521;
  return {w.channel, w.sequence, std::to_string(w.log_ns), std::to_string(w.publish_ns), w.data.size(), sum};
}

nlohmann::json official_reading(const std::string& path) {
  const test::CommandResult result = test::run_node("mcap_check.mjs", {path});
  EXPECT_EQ(result.status, 0) << "the official readers refused " << path;
  return result.status == 0 ? nlohmann::json::parse(result.output) : nlohmann::json();
}

TEST(McapWriter, OfficialReadersFindEveryMessageThroughTheIndexesAndTheStream) {
  SWOOP_SKIP_WITHOUT_NPM_TOOLS();
  const std::string path = (test::temp_dir("mcap_writer") / "two_channels.mcap").string();
  std::vector<Written> written;
  {
    McapWriter mcap(path, "x-swoop", 4096);  // small chunks: many chunks, messages across them
    const std::vector<std::uint8_t> descriptor = {1, 2, 3};
    const std::uint16_t image = mcap.add_schema("foxglove.CompressedImage", "protobuf", descriptor);
    const std::uint16_t status = mcap.add_schema("swoop.Status", "jsonschema", std::vector<std::uint8_t>(10, '{'));
    const std::uint16_t color =
        mcap.add_channel({image, "/camera/color/compressed", "protobuf", {{"frame", "camera"}}});
    const std::uint16_t log = mcap.add_channel({status, "/swoop/status", "json", {}});
    for (std::uint32_t i = 0; i < 60; ++i) {
      const std::uint16_t channel = i % 3 == 0 ? log : color;
      Written w{channel, i, 1'000'000'000ull + i * 33'000'000ull, 999'000'000ull + i * 33'000'000ull, {}};
      w.data.resize(channel == color ? 700 + 37 * i : 20);
      for (std::size_t k = 0; k < w.data.size(); ++k) w.data[k] = static_cast<std::uint8_t>(k * 7 + i);
      mcap.write(w.channel, w.sequence, w.log_ns, w.publish_ns, w.data);
      written.push_back(std::move(w));
    }
    mcap.close();
  }
  const nlohmann::json found = official_reading(path);
  ASSERT_FALSE(found.is_null());
  EXPECT_EQ(found["profile"], "x-swoop");
  EXPECT_EQ(found["library"], "swoop");
  ASSERT_EQ(found["schemas"].size(), 2u);
  EXPECT_EQ(found["schemas"][0]["name"], "foxglove.CompressedImage");
  EXPECT_EQ(found["schemas"][0]["encoding"], "protobuf");
  EXPECT_EQ(found["schemas"][0]["size"], 3);
  ASSERT_EQ(found["channels"].size(), 2u);
  EXPECT_EQ(found["channels"][0]["topic"], "/camera/color/compressed");
  EXPECT_EQ(found["channels"][0]["schemaId"], 1);
  EXPECT_EQ(found["channels"][0]["metadata"]["frame"], "camera");
  EXPECT_EQ(found["channels"][1]["messageEncoding"], "json");
  EXPECT_EQ(found["statistics"]["messageCount"], "60");
  EXPECT_EQ(found["statistics"]["channelMessageCounts"]["0"], "40");
  EXPECT_EQ(found["statistics"]["channelMessageCounts"]["1"], "20");
  EXPECT_EQ(found["statistics"]["messageStartTime"], "1000000000");
  EXPECT_EQ(found["statistics"]["messageEndTime"], std::to_string(1'000'000'000ull + 59 * 33'000'000ull));
  EXPECT_GT(found["statistics"]["chunkCount"].get<int>(), 5);
  EXPECT_EQ(found["chunkIndexes"], found["statistics"]["chunkCount"]);
  EXPECT_EQ(found["summaryOffsets"].size(), 4u);  // schemas, channels, statistics, chunk indexes
  nlohmann::json expected = nlohmann::json::array();
  for (const Written& w : written) expected.push_back(described(w));
  EXPECT_EQ(found["indexedMessages"], expected);  // in log-time order, through the message indexes
  EXPECT_EQ(found["streamedMessages"], expected);
}

TEST(McapWriter, AnEmptyFileIsStillValid) {
  SWOOP_SKIP_WITHOUT_NPM_TOOLS();
  const std::string path = (test::temp_dir("mcap_writer") / "empty.mcap").string();
  McapWriter(path).close();
  const nlohmann::json found = official_reading(path);
  ASSERT_FALSE(found.is_null());
  EXPECT_EQ(found["statistics"]["messageCount"], "0");
  EXPECT_TRUE(found["indexedMessages"].empty());
}

TEST(McapWriter, UnknownIdsAndUnwritablePathsAreNamedErrors) {
  const std::string path = (test::temp_dir("mcap_writer") / "errors.mcap").string();
  McapWriter mcap(path);
  EXPECT_EQ(test::error_code_of([&] { mcap.add_channel({7, "/x", "json", {}}); }), ErrorCode::invalid_argument);
  EXPECT_EQ(test::error_code_of([&] { mcap.write(3, 0, 0, 0, {}); }), ErrorCode::invalid_argument);
  EXPECT_EQ(test::error_code_of([] { McapWriter("/nonexistent/dir/x.mcap"); }), ErrorCode::unreadable_file);
}

}  // namespace
}  // namespace swoop
