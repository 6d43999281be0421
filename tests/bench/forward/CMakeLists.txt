# bench_forward [SCENE] [PHOTONS]: photon path segments per second of the forward tracer against
# raw Embree rtcIntersect1 on the same triangles, in the same run, one thread and all cores.
add_executable(bench_forward bench_forward.cpp)
target_link_libraries(bench_forward PRIVATE lampyris::trace embree TBB::tbb lampyris::warnings)
target_compile_definitions(bench_forward PRIVATE LAMPYRIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# bench_packets [SCENE] [PHOTONS]: would packet tracing pay? Raw Embree on the tracer's rays,
# one ray at a time in path order against packets of 8 and 16 in wavefront order, one thread.
add_executable(bench_packets bench_packets.cpp)
target_link_libraries(bench_packets PRIVATE lampyris::trace embree TBB::tbb lampyris::warnings)
target_compile_definitions(bench_packets PRIVATE LAMPYRIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
