#pragma once
// MCAP files (https://mcap.dev/spec), the container Foxglove, Lichtblick, Rerun
// and rosbag2 open: messages go into zstd-compressed chunks, each followed by
// its message indexes; closing writes the summary (schemas, channels,
// statistics, chunk indexes), the summary offsets and the footer, so readers
// can seek by time and topic. Every chunk carries the CRC-32 of its records and
// the footer that of the summary; the data section's CRC is written as 0 ("not
// computed"), as the reference C++ writer does.

#include <cstdint>
#include <fstream>
#include <map>
#include <span>
#include <string>
#include <vector>

namespace swoop {

struct McapChannelInfo {
  std::uint16_t schema_id = 0;  // 0: no schema
  std::string topic;
  std::string message_encoding;  // "protobuf", "json", "cdr", ...
  std::map<std::string, std::string> metadata;
};

class McapWriter {
 public:
  // Throws swoop::Error(unreadable_file) when the file cannot be created. Chunks close at about
  // `chunk_bytes` of uncompressed records.
  explicit McapWriter(const std::string& path, std::string profile = "", std::size_t chunk_bytes = 4 << 20);
  ~McapWriter();  // closes, if close() was not called (errors then go unreported)
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  // Returns the new schema's id (1, 2, ...). encoding: "protobuf" (data: a FileDescriptorSet), "jsonschema", ...
  std::uint16_t add_schema(const std::string& name, const std::string& encoding, std::span<const std::uint8_t> data);
  // Returns the new channel's id (0, 1, ...). Throws swoop::Error(invalid_argument) for an unknown schema id.
  std::uint16_t add_channel(const McapChannelInfo& channel);
  // log_time and publish_time in nanoseconds. Throws swoop::Error(invalid_argument) for an unknown channel,
  // unreadable_file when the disk refuses the bytes.
  void write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns, std::uint64_t publish_time_ns,
             std::span<const std::uint8_t> data);
  // Writes the last chunk, the summary and the footer. Throws swoop::Error(unreadable_file).
  void close();

  std::uint64_t messages_written() const { return message_count_; }

 private:
  struct ChunkIndexEntry;
  void flush_chunk();
  void put_record(std::vector<std::uint8_t>& out, std::uint8_t opcode, const std::vector<std::uint8_t>& body);
  void write_bytes(const std::vector<std::uint8_t>& bytes);

  std::string path_;
  std::ofstream out_;
  std::uint64_t offset_ = 0;  // bytes written to the file
  std::size_t chunk_bytes_;
  bool closed_ = false;
  std::vector<std::vector<std::uint8_t>> schema_records_, channel_records_;  // bodies, for the summary
  // The open chunk: its records, message index entries per channel, time range.
  std::vector<std::uint8_t> chunk_;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index_entries_;
  std::uint64_t chunk_start_ns_ = 0, chunk_end_ns_ = 0;
  std::vector<std::vector<std::uint8_t>> chunk_indexes_;  // ChunkIndex bodies
  std::map<std::uint16_t, std::uint64_t> channel_message_counts_;
  std::uint64_t message_count_ = 0, start_ns_ = 0, end_ns_ = 0;
};

}  // namespace swoop
