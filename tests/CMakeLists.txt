# One folder of tests per library; each adds its executables with lampyris_test().
foreach(dir core photometry bsdf cad scene trace regulation apps reference)
  if(dir STREQUAL "cad" AND NOT TARGET lampyris_cad)
    continue()  # built without OpenCASCADE (LAMPYRIS_CAD=OFF)
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
if(LAMPYRIS_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

# The repository stands alone: no build input, test, CI script or document names a path outside
# it (self_contained.cmake). The second test runs the same check on a tree made here with one
# such path and passes only if the check names it: the check itself can fail.
add_test(NAME RepositoryNamesNoPathOutsideIt
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/self_contained.cmake)
set(outside_fixture ${CMAKE_CURRENT_BINARY_DIR}/self-contained-fixture)
file(WRITE ${outside_fixture}/tests/CMakeLists.txt "# fixture\nset(lamp \"\${PROJECT_SOURCE_DIR}/..\/shared/lamp.step\")\n")
add_test(NAME RepositoryCheckFindsAnOutsidePath
  COMMAND ${CMAKE_COMMAND} -DROOT=${outside_fixture} -P ${CMAKE_CURRENT_SOURCE_DIR}/self_contained.cmake)
set_tests_properties(RepositoryCheckFindsAnOutsidePath PROPERTIES
  PASS_REGULAR_EXPRESSION "tests/CMakeLists.txt:2: names a path outside the repository")

# The size check CI runs (.ci/check-sizes, by .ci/check-conventions) on hand-made C++ snippets.
if(NOT Python3_EXECUTABLE)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
endif()
add_test(NAME ci_check_sizes_selftest COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/ci/test_check_sizes.py)
