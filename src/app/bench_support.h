#pragma once
// Timing helpers shared by the `swoop bench` tables.

#include <algorithm>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/statistics.h"
#include "core/stopwatch.h"

namespace swoop::app {

using swoop::median;

// Keeps results alive so the optimiser cannot drop the timed work.
inline volatile std::size_t g_bench_sink = 0;

template <class F>
double time_ms(F&& work) {
  Stopwatch watch;
  g_bench_sink = g_bench_sink + work();
  return watch.elapsed_ms();
}

// One warm-up, then `repeat` timed runs in a row, so each implementation runs in its own steady state.
template <class F>
std::vector<double> runs(int repeat, F&& work) {
  time_ms(work);
  std::vector<double> times;
  for (int r = 0; r < repeat; ++r) times.push_back(time_ms(work));
  return times;
}

inline void append(std::vector<double>& to, const std::vector<double>& from) {
  to.insert(to.end(), from.begin(), from.end());
}

// Model files for the segmenter bench; an empty path leaves that backend out (YOLOX: the default model's).
struct SegmenterModels {
  std::string yolox, maskrcnn_graph, maskrcnn_weights, yoloseg;
};

void run_segmenter_bench(const std::string& data_dir, int repeat, const SegmenterModels& models,
                         const std::string& json_path);
void run_range_bench(const std::string& data_dir, int repeat, const std::string& json_path);
void run_codec_bench(const std::string& data_dir, int repeat, const std::string& json_path);
void run_transport_bench(const std::string& data_dir, int repeat, const std::string& json_path);

}  // namespace swoop::app
