# Photon binning against bidirectional illuminance receivers: noise after the same time.
# Run: bench_illuminance [seconds-per-method] [scene.yaml]
add_executable(bench_illuminance bench_illuminance.cpp)
target_include_directories(bench_illuminance PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(bench_illuminance PRIVATE lampyris::trace lampyris::warnings)
