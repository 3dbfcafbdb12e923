# Google Benchmark micro-benchmarks, mirroring the library layout; `swoop bench`
# is the side-by-side comparison against Open3D on the real frames.
find_package(benchmark REQUIRED)
add_executable(swoop_microbench microbench_main.cpp cloud/cloud_benchmarks.cpp grasp/grasp_benchmarks.cpp
               segmentation/segmentation_benchmarks.cpp zmq/gate_benchmarks.cpp)
swoop_warnings(swoop_microbench)
target_link_libraries(swoop_microbench PRIVATE swoop_cloud swoop_grasp swoop_sim swoop_reference swoop_segmentation swoop_io
                      swoop_transport benchmark::benchmark)

# The hostile ZMTP peer of the memory tests, for scripts/bench_memory_attacks.sh.
add_executable(swoop_zmtp_flood zmq/zmtp_flood.cpp)
swoop_warnings(swoop_zmtp_flood)
target_include_directories(swoop_zmtp_flood PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(swoop_zmtp_flood PRIVATE swoop_curve sodium)
