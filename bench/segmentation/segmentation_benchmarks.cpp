// The geometric segmenter per 640x480 frame: the synthetic frame, and the real
// frames with exact masks when ../shared/data is present.

#include <benchmark/benchmark.h>

#include "io/real_data.h"
#include "segmentation/geometric_segmenter.h"
#include "sim/synthetic_scene.h"

namespace {

void BM_GeometricSegmenterSynthetic(benchmark::State& state) {
  const auto frame = swoop::render_bottle_scene();
  const swoop::GeometricSegmenter segmenter(frame.intrinsics);
  for (auto _ : state) benchmark::DoNotOptimize(segmenter.segment(frame.depth).size());
}
BENCHMARK(BM_GeometricSegmenterSynthetic)->Unit(benchmark::kMillisecond);

// The frames `swoop camera --source synthetic` streams: with the sensor's millimetre noise.
void BM_GeometricSegmenterSyntheticNoisy(benchmark::State& state) {
  swoop::SyntheticSceneConfig scene;
  scene.depth_noise_m = 0.001;
  const auto frame = swoop::render_bottle_scene(scene);
  const swoop::GeometricSegmenter segmenter(frame.intrinsics);
  for (auto _ : state) benchmark::DoNotOptimize(segmenter.segment(frame.depth).size());
}
BENCHMARK(BM_GeometricSegmenterSyntheticNoisy)->Unit(benchmark::kMillisecond);

// The whole segmenter, and its first half alone (depth in metres, planes, support, creases): the second half
// (components, merging, instances) costs the difference.
template <bool kAnalyseOnly>
void BM_GeometricRealFrame(benchmark::State& state) {
  const auto frames = swoop::real_masked_frames(swoop::default_data_dir());
  const auto index = static_cast<std::size_t>(state.range(0));
  if (index >= frames.size()) {
    state.SkipWithError(("real data not found at " + swoop::default_data_dir()).c_str());
    return;
  }
  const auto frame = swoop::load_real_frame(frames[index]);
  const swoop::GeometricSegmenter segmenter(frames[index].intrinsics);
  state.SetLabel(frames[index].name);
  for (auto _ : state) {
    if constexpr (kAnalyseOnly) {
      benchmark::DoNotOptimize(segmenter.analyse(frame.depth).planes.size());
    } else {
      benchmark::DoNotOptimize(segmenter.segment(frame.depth).size());
    }
  }
}
void BM_GeometricSegmenterRealFrame(benchmark::State& state) { BM_GeometricRealFrame<false>(state); }
void BM_GeometricAnalyseRealFrame(benchmark::State& state) { BM_GeometricRealFrame<true>(state); }
BENCHMARK(BM_GeometricSegmenterRealFrame)->DenseRange(0, 6)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GeometricAnalyseRealFrame)->DenseRange(0, 6)->Unit(benchmark::kMillisecond);

}  // namespace
