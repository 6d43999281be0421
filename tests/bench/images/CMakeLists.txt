# Study: RMSE against a long reference versus time for bidirectional, forward-only and
# backward-only lit-appearance images. Run: bench_images [seconds-per-method] [reference-seconds]
add_executable(bench_images bench_images.cpp)
target_link_libraries(bench_images PRIVATE lampyris::trace lampyris::warnings)
