# Benchmark: tracer segments/s against raw Embree from 10^3 to 10^7 triangles on 1 and
# 2 threads, bytes per visibility point (bench_scaling); 1 and 2 MPI ranks (bench_ranks.sh).
add_executable(bench_scaling bench_scaling.cpp)
target_link_libraries(bench_scaling PRIVATE lampyris::trace embree TBB::tbb lampyris::warnings)
