#include "recording/mcap_writer.h"

#include <zlib.h>
#include <zstd.h>

#include <algorithm>
#include <cstring>

#include "core/error.h"

namespace swoop {

namespace {

constexpr std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};

enum Opcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kStatistics = 0x0B,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

constexpr int kZstdLevel = 1;

// Appends through memcpy: GCC 12 warns falsely (stringop-overflow) on vector::insert of small spans.
void append(std::vector<std::uint8_t>& out, std::span<const std::uint8_t> bytes) {
  if (bytes.empty()) return;
  const std::size_t at = out.size();
  out.resize(at + bytes.size());
  std::memcpy(out.data() + at, bytes.data(), bytes.size());
}

// The spec's serialisation: little-endian integers, strings and byte arrays with a u32 length.
class Bytes {
 public:
  Bytes& u8(std::uint8_t v) {
    out_.push_back(v);
    return *this;
  }
  Bytes& u16(std::uint16_t v) { return little_endian(v, 2); }
  Bytes& u32(std::uint32_t v) { return little_endian(v, 4); }
  Bytes& u64(std::uint64_t v) { return little_endian(v, 8); }
  Bytes& raw(std::span<const std::uint8_t> bytes) {
    append(out_, bytes);
    return *this;
  }
  Bytes& string(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size()));
    return raw({reinterpret_cast<const std::uint8_t*>(s.data()), s.size()});
  }
  // A Map or Array: its u32 byte length, then what `fill` writes.
  template <class Fill>
  Bytes& prefixed(Fill&& fill) {
    Bytes inner;
    fill(inner);
    u32(static_cast<std::uint32_t>(inner.out_.size()));
    return raw(inner.out_);
  }
  std::vector<std::uint8_t> take() { return std::move(out_); }

 private:
  Bytes& little_endian(std::uint64_t v, int bytes) {
    for (int i = 0; i < bytes; ++i) out_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
    return *this;
  }
  std::vector<std::uint8_t> out_;
};

std::uint32_t crc32_of(std::span<const std::uint8_t> bytes) {
  return static_cast<std::uint32_t>(crc32(0L, bytes.data(), static_cast<uInt>(bytes.size())));
}

std::vector<std::uint8_t> zstd_compressed(std::span<const std::uint8_t> records) {
  std::vector<std::uint8_t> out(ZSTD_compressBound(records.size()));
  const std::size_t size = ZSTD_compress(out.data(), out.size(), records.data(), records.size(), kZstdLevel);
  if (ZSTD_isError(size)) throw Error(ErrorCode::invalid_argument, std::string("zstd: ") + ZSTD_getErrorName(size));
  out.resize(size);
  return out;
}

}  // namespace

McapWriter::McapWriter(const std::string& path, std::string profile, std::size_t chunk_bytes)
    : path_(path), out_(path, std::ios::binary | std::ios::trunc), chunk_bytes_(chunk_bytes) {
  if (!out_) throw Error(ErrorCode::unreadable_file, path + ": cannot create the MCAP file");
  std::vector<std::uint8_t> start(std::begin(kMagic), std::end(kMagic));
  put_record(start, kHeader, Bytes().string(profile).string("swoop").take());
  write_bytes(start);
}

McapWriter::~McapWriter() {
  try {
    close();
  } catch (const Error&) {  // a destructor cannot report it; close() does
  }
}

void McapWriter::put_record(std::vector<std::uint8_t>& out, std::uint8_t opcode,
                            const std::vector<std::uint8_t>& body) {
  append(out, Bytes().u8(opcode).u64(body.size()).take());
  append(out, body);
}

void McapWriter::write_bytes(const std::vector<std::uint8_t>& bytes) {
  out_.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!out_) throw Error(ErrorCode::unreadable_file, path_ + ": writing the MCAP file failed");
  offset_ += bytes.size();
}

std::uint16_t McapWriter::add_schema(const std::string& name, const std::string& encoding,
                                     std::span<const std::uint8_t> data) {
  const auto id = static_cast<std::uint16_t>(schema_records_.size() + 1);
  schema_records_.push_back(
      Bytes().u16(id).string(name).string(encoding).u32(static_cast<std::uint32_t>(data.size())).raw(data).take());
  put_record(chunk_, kSchema, schema_records_.back());  // in the data section before any channel uses it
  return id;
}

std::uint16_t McapWriter::add_channel(const McapChannelInfo& channel) {
  if (channel.schema_id > schema_records_.size()) {
    throw Error(ErrorCode::invalid_argument, "MCAP channel " + channel.topic + " names an unknown schema");
  }
  const auto id = static_cast<std::uint16_t>(channel_records_.size());
  channel_records_.push_back(Bytes()
                                 .u16(id)
                                 .u16(channel.schema_id)
                                 .string(channel.topic)
                                 .string(channel.message_encoding)
                                 .prefixed([&](Bytes& map) {
                                   for (const auto& [key, value] : channel.metadata) map.string(key).string(value);
                                 })
                                 .take());
  put_record(chunk_, kChannel, channel_records_.back());
  return id;
}

void McapWriter::write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
                       std::uint64_t publish_time_ns, std::span<const std::uint8_t> data) {
  if (channel_id >= channel_records_.size()) {
    throw Error(ErrorCode::invalid_argument, "MCAP message on unknown channel " + std::to_string(channel_id));
  }
  const bool chunk_has_messages = !chunk_index_entries_.empty();
  chunk_start_ns_ = chunk_has_messages ? std::min(chunk_start_ns_, log_time_ns) : log_time_ns;
  chunk_end_ns_ = chunk_has_messages ? std::max(chunk_end_ns_, log_time_ns) : log_time_ns;
  start_ns_ = message_count_ > 0 ? std::min(start_ns_, log_time_ns) : log_time_ns;
  end_ns_ = message_count_ > 0 ? std::max(end_ns_, log_time_ns) : log_time_ns;
  chunk_index_entries_[channel_id].emplace_back(log_time_ns, chunk_.size());
  put_record(chunk_, kMessage,
             Bytes().u16(channel_id).u32(sequence).u64(log_time_ns).u64(publish_time_ns).raw(data).take());
  ++message_count_;
  ++channel_message_counts_[channel_id];
  if (chunk_.size() >= chunk_bytes_) flush_chunk();
}

void McapWriter::flush_chunk() {
  if (chunk_.empty()) return;
  const std::vector<std::uint8_t> compressed = zstd_compressed(chunk_);
  std::vector<std::uint8_t> records;
  put_record(records, kChunk,
             Bytes()
                 .u64(chunk_start_ns_)
                 .u64(chunk_end_ns_)
                 .u64(chunk_.size())
                 .u32(crc32_of(chunk_))
                 .string("zstd")
                 .u64(compressed.size())
                 .raw(compressed)
                 .take());
  const std::uint64_t chunk_start = offset_, chunk_length = records.size();
  std::map<std::uint16_t, std::uint64_t> index_offsets;
  for (const auto& channel_entries : chunk_index_entries_) {
    const std::uint16_t channel = channel_entries.first;
    const auto& entries = channel_entries.second;
    index_offsets[channel] = offset_ + records.size();
    put_record(records, kMessageIndex,
               Bytes()
                   .u16(channel)
                   .prefixed([&entries](Bytes& array) {
                     for (const auto& [time, offset] : entries) array.u64(time).u64(offset);
                   })
                   .take());
  }
  write_bytes(records);
  chunk_indexes_.push_back(Bytes()
                               .u64(chunk_start_ns_)
                               .u64(chunk_end_ns_)
                               .u64(chunk_start)
                               .u64(chunk_length)
                               .prefixed([&](Bytes& map) {
                                 for (const auto& [channel, offset] : index_offsets) map.u16(channel).u64(offset);
                               })
                               .u64(records.size() - chunk_length)
                               .string("zstd")
                               .u64(compressed.size())
                               .u64(chunk_.size())
                               .take());
  chunk_.clear();
  chunk_index_entries_.clear();
  chunk_start_ns_ = chunk_end_ns_ = 0;
}

void McapWriter::close() {
  if (closed_) return;
  closed_ = true;
  flush_chunk();
  std::vector<std::uint8_t> data_end;
  put_record(data_end, kDataEnd, Bytes().u32(0).take());
  write_bytes(data_end);

  // The summary, grouped by opcode, and where each group lies.
  const std::uint64_t summary_start = offset_;
  std::vector<std::uint8_t> summary;
  std::vector<std::vector<std::uint8_t>> offsets;
  auto group = [&](std::uint8_t opcode, const std::vector<std::vector<std::uint8_t>>& bodies) {
    if (bodies.empty()) return;
    const std::uint64_t start = summary_start + summary.size();
    for (const auto& body : bodies) put_record(summary, opcode, body);
    offsets.push_back(Bytes().u8(opcode).u64(start).u64(summary_start + summary.size() - start).take());
  };
  group(kSchema, schema_records_);
  group(kChannel, channel_records_);
  group(kStatistics, {Bytes()
                          .u64(message_count_)
                          .u16(static_cast<std::uint16_t>(schema_records_.size()))
                          .u32(static_cast<std::uint32_t>(channel_records_.size()))
                          .u32(0)  // attachments
                          .u32(0)  // metadata
                          .u32(static_cast<std::uint32_t>(chunk_indexes_.size()))
                          .u64(start_ns_)
                          .u64(end_ns_)
                          .prefixed([&](Bytes& map) {
                            for (const auto& [channel, count] : channel_message_counts_) map.u16(channel).u64(count);
                          })
                          .take()});
  group(kChunkIndex, chunk_indexes_);
  const std::uint64_t summary_offset_start = summary_start + summary.size();
  for (const auto& body : offsets) put_record(summary, kSummaryOffset, body);

  // The footer's CRC covers the summary through the footer's own offset fields.
  std::vector<std::uint8_t> tail = summary;
  const std::vector<std::uint8_t> footer_start =
      Bytes().u8(kFooter).u64(8 + 8 + 4).u64(summary_start).u64(summary_offset_start).take();
  append(tail, footer_start);
  append(tail, Bytes().u32(crc32_of(tail)).raw(kMagic).take());
  write_bytes(tail);
  out_.close();
  if (!out_) throw Error(ErrorCode::unreadable_file, path_ + ": closing the MCAP file failed");
}

}  // namespace swoop
