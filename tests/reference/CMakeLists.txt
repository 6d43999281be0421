# Tools that write the stored references of tests/data/reference (not tests: each is run by
# the script beside it, which documents its budget).
add_executable(make_rear_lamp_reference make_rear_lamp_reference.cpp)
# GoogleTest for the CLI helper of tests/support (cli.h fails a test on a sanitizer's exit code).
target_link_libraries(make_rear_lamp_reference PRIVATE lampyris::core yaml-cpp GTest::gtest lampyris::warnings)
target_include_directories(make_rear_lamp_reference PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(make_rear_lamp_reference PRIVATE
  LAMPYRIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" LAMPYRIS_BINARY_DIR="${PROJECT_BINARY_DIR}" LAMPYRIS_EXE="$<TARGET_FILE:lampyris>")
add_dependencies(make_rear_lamp_reference lampyris)
