// Micro-benchmarks of the cloud filters against Open3D on the built-in synthetic frame.

#include <benchmark/benchmark.h>
#include <open3d/geometry/PointCloud.h>

#include "cloud/radius_outlier_removal.h"
#include "cloud/rgbd_to_cloud.h"
#include "cloud/voxel_downsample.h"
#include "reference/open3d_reference.h"
#include "sim/synthetic_scene.h"

namespace {

// The whole synthetic frame as a cloud: a realistic, dense input for the filters.
const swoop::PointCloud& scene_cloud() {
  static const swoop::PointCloud cloud = [] {
    const auto frame = swoop::render_bottle_scene();
    const swoop::MaskedCloudBuilder builder(frame.intrinsics);
    const cv::Mat everything(frame.depth.size(), CV_8UC1, cv::Scalar(255));
    return builder.build(frame.depth, everything, frame.color_bgr);
  }();
  return cloud;
}

void BM_VoxelOurs(benchmark::State& state) {
  const swoop::VoxelDownsample voxel(0.01);
  for (auto _ : state) benchmark::DoNotOptimize(voxel.apply(scene_cloud()).size());
}
BENCHMARK(BM_VoxelOurs)->Unit(benchmark::kMillisecond);

void BM_VoxelOpen3D(benchmark::State& state) {
  const auto o3d = swoop::reference::to_open3d(scene_cloud());
  for (auto _ : state) benchmark::DoNotOptimize(o3d.VoxelDownSample(0.01)->points_.size());
}
BENCHMARK(BM_VoxelOpen3D)->Unit(benchmark::kMillisecond);

void BM_RadiusOurs(benchmark::State& state) {
  const auto voxelised = swoop::VoxelDownsample(0.01).apply(scene_cloud());
  const swoop::RadiusOutlierRemoval radius(16, 0.05);
  for (auto _ : state) benchmark::DoNotOptimize(radius.inliers(voxelised).size());
}
BENCHMARK(BM_RadiusOurs)->Unit(benchmark::kMillisecond);

void BM_RadiusOpen3D(benchmark::State& state) {
  swoop::reference::use_single_thread();
  const auto o3d = swoop::reference::to_open3d(swoop::VoxelDownsample(0.01).apply(scene_cloud()));
  for (auto _ : state) benchmark::DoNotOptimize(std::get<1>(o3d.RemoveRadiusOutliers(16, 0.05)).size());
}
BENCHMARK(BM_RadiusOpen3D)->Unit(benchmark::kMillisecond);

}  // namespace
