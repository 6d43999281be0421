# CAD import tests. The probe imports one file in a child process, so a crash or hang of
# OpenCASCADE shows up as a signal or a timeout instead of killing the test runner.
add_executable(cad_import_probe import_probe.cpp)
target_link_libraries(cad_import_probe PRIVATE lampyris::cad lampyris::warnings)

file(GLOB CAD_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
list(APPEND CAD_TESTS ${CMAKE_CURRENT_SOURCE_DIR}/child_process.cpp)
lampyris_test(test_cad SOURCES ${CAD_TESTS} LIBS lampyris::cad Eigen3::Eigen yaml-cpp)
target_compile_definitions(test_cad PRIVATE
  CAD_IMPORT_PROBE="$<TARGET_FILE:cad_import_probe>"
  LAMPYRIS_CLI="$<TARGET_FILE:lampyris>")
add_dependencies(test_cad cad_import_probe)
