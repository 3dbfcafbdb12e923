// Micro-benchmarks of the grasp stage on the built-in synthetic frame.

#include <benchmark/benchmark.h>

#include "grasp/grasp_planner.h"
#include "sim/synthetic_scene.h"

namespace {

const swoop::SyntheticFrame& frame() {
  static const swoop::SyntheticFrame f = swoop::render_bottle_scene();
  return f;
}

void BM_PlanSyntheticFrame(benchmark::State& state) {
  const swoop::GraspPlanner planner({}, frame().intrinsics);
  for (auto _ : state) {
    benchmark::DoNotOptimize(planner.plan(frame().depth, frame().mask, frame().color_bgr, frame().pose).status);
  }
}
BENCHMARK(BM_PlanSyntheticFrame)->Unit(benchmark::kMillisecond);

void BM_ContactsClosingAxisVsOriginal(benchmark::State& state) {
  swoop::PlannerConfig config;
  config.grasp.contact_method =
      state.range(0) ? swoop::ContactMethod::original_farthest_pair : swoop::ContactMethod::across_line_of_sight;
  const swoop::GraspPlanner planner(config, frame().intrinsics);
  const auto plan = planner.plan(frame().depth, frame().mask, frame().color_bgr, frame().pose);
  const auto axis = swoop::line_of_sight_closing_axis(plan.fused_axes, true);
  for (auto _ : state) {
    if (state.range(0)) {
      benchmark::DoNotOptimize(swoop::contacts_original_farthest_pair(plan.fused_cloud, plan.candidates));
    } else {
      benchmark::DoNotOptimize(swoop::contacts_along_axis(plan.fused_cloud, plan.candidates, axis));
    }
  }
}
BENCHMARK(BM_ContactsClosingAxisVsOriginal)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
