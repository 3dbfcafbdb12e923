// The micro-benchmarks run with the memory policy of swoop's processes: freed
// per-frame memory is kept for reuse, so a run times the work and not the
// kernel faulting the same pages in again (on a whole-frame voxel filter that
// was nine tenths of the time).

#include <benchmark/benchmark.h>

#include "core/memory.h"

int main(int argc, char** argv) {
  swoop::keep_freed_memory_for_reuse();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
