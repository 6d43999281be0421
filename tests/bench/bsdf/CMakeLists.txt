# Throughput of every BSDF's eval() and sample() (calls per second), Google Benchmark.
find_package(benchmark REQUIRED)
add_executable(bench_bsdf bench_bsdf.cpp)
target_link_libraries(bench_bsdf PRIVATE lampyris::bsdf lampyris::warnings benchmark::benchmark)
target_compile_definitions(bench_bsdf PRIVATE LAMPYRIS_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
