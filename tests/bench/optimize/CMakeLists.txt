# Study: lampyris optimize against a grid search over the same parameters, and the time of one
# evaluation after a flux-only change and after a change to one generated part (bench_optimize).
add_executable(bench_optimize bench_optimize.cpp)
target_link_libraries(bench_optimize PRIVATE lampyris::run lampyris::warnings)
target_compile_definitions(bench_optimize PRIVATE LAMPYRIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
