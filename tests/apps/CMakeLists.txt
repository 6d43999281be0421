file(GLOB APP_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
lampyris_test(test_apps SOURCES ${APP_TESTS} LIBS lampyris::trace lampyris::regulation lampyris::photometry lampyris::core yaml-cpp ZLIB::ZLIB)
target_include_directories(test_apps PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
add_dependencies(test_apps lampyris)
target_compile_definitions(test_apps PRIVATE LAMPYRIS_EXE="$<TARGET_FILE:lampyris>")
# The MPI tests run the binary under mpirun; built without MPI they are compiled all the same and
# report themselves skipped (LAMPYRIS_MPIEXEC empty).
if(MPI_CXX_FOUND)
  target_compile_definitions(test_apps PRIVATE LAMPYRIS_MPIEXEC="${MPIEXEC_EXECUTABLE}")
else()
  target_compile_definitions(test_apps PRIVATE LAMPYRIS_MPIEXEC="")
endif()
