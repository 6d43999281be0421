# The Python module `lampyris` (pybind11 over the libraries and the run pipeline libs/run), built
# into build/python: PYTHONPATH=build/python python3 -c "import lampyris".
file(GLOB PYTHON_MODULE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(lampyris_python MODULE NO_EXTRAS ${PYTHON_MODULE_SOURCES})  # no LTO: the time is in the libraries
set_target_properties(lampyris_python PROPERTIES OUTPUT_NAME lampyris
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(lampyris_python PRIVATE lampyris::run lampyris::warnings)
lampyris_precompile(lampyris_python <pybind11/pybind11.h> <pybind11/numpy.h> <pybind11/stl.h>)
# The static libraries' symbols stay inside the module (no clash with another extension).
target_link_options(lampyris_python PRIVATE -Wl,--exclude-libs,ALL)

if(LAMPYRIS_TESTS)
  # The pytest suite (python/tests) as one CTest test, run by Debian's interpreter on the
  # module just built; the CLI comparisons call the lampyris command of the same build.
  add_test(NAME python_api
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_api PROPERTIES TIMEOUT 600 ENVIRONMENT
                       "PYTHONPATH=${PROJECT_BINARY_DIR}/python;LAMPYRIS_EXE=$<TARGET_FILE:lampyris>;MPLBACKEND=Agg")
  # The flux-sweep example on the sample lamp, two steps with few photons: it keeps working.
  add_test(NAME python_example_flux_sweep
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/flux_sweep.py --fluxes 5 7 --photons-per-pass 50000
                   --max-seconds 1 --out ${PROJECT_BINARY_DIR}/examples/flux-sweep)
  set_tests_properties(python_example_flux_sweep PROPERTIES TIMEOUT 600 ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python")
endif()
