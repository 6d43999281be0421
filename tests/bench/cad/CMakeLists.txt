# bench_cad_import [STEP...]: import and tessellation time, cold and from the cache. A plain
# timing program, not a test: it asserts nothing.
if(TARGET lampyris_cad)
  add_executable(bench_cad_import bench_cad_import.cpp)
  target_link_libraries(bench_cad_import PRIVATE lampyris::cad lampyris::warnings)
  target_compile_definitions(bench_cad_import PRIVATE
    LAMPYRIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" LAMPYRIS_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
endif()
