// libFuzzer target: both recording readers (swoop's own format and MCAP) on an
// arbitrary file. Any input must give frames and an end, or a swoop::Error;
// anything else (a crash, a sanitizer report, another exception) is a bug.

#include <unistd.h>

#include <cstdint>
#include <fstream>
#include <string>

#include "core/error.h"
#include "recording/frame_mcap.h"
#include "recording/frame_recording.h"

namespace {

constexpr int kMostFrames = 64;

template <class Reader>
void read_all(const std::string& path) {
  try {
    Reader reader(path);
    for (int i = 0; i < kMostFrames && reader.next(); ++i) {
    }
  } catch (const swoop::Error&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/swoop_fuzz_recording_" + std::to_string(::getpid());
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  read_all<swoop::FrameRecordingReader>(path);
  // The MCAP magic first, so that the fuzzer reaches the records without having to find it.
  {
    static constexpr char kMagic[8] = {'\x89', 'M', 'C', 'A', 'P', '0', '\r', '\n'};
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(kMagic, sizeof kMagic);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  read_all<swoop::FrameMcapReader>(path);
  return 0;
}
