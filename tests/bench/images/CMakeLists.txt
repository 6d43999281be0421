# Study: RMSE against a long reference versus time for bidirectional, forward-only and
# backward-only lit-appearance images. Run: bench_images [seconds-per-method] [reference-seconds]
add_executable(bench_images bench_images.cpp)
target_link_libraries(bench_images PRIVATE lampyris::trace lampyris::warnings)

# A diffuser lit only through a mirror against its analytic luminance: time to a per-pixel
# relative RMSE. Run: bench_mirror_lit [seconds]
add_executable(bench_mirror_lit bench_mirror_lit.cpp)
target_include_directories(bench_mirror_lit PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(bench_mirror_lit PRIVATE lampyris::trace lampyris::warnings)

# The sample lamp's image to its noise target: photons_per_pass every pass against the plan's
# photon balance, in the same run. Run: bench_lamp_image [scene.yaml]
add_executable(bench_lamp_image bench_lamp_image.cpp)
target_link_libraries(bench_lamp_image PRIVATE lampyris::trace lampyris::warnings)
target_compile_definitions(bench_lamp_image PRIVATE LAMPYRIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
