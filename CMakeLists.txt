cmake_minimum_required(VERSION 3.25)
project(Lampyris VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the tracer is useless in Debug for anything but stepping through.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Nothing reads errno after a math call: without this, every sqrt carries a check and a libm
# call for negative arguments (it sat on the tracer's hot path, after each normalisation).
add_compile_options(-fno-math-errno)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

option(LAMPYRIS_TESTS "Build the tests" ON)
option(LAMPYRIS_BENCH "Build the benchmarks" ON)
option(LAMPYRIS_CAD "Build STEP import (OpenCASCADE, OpenMesh)" ON)
option(LAMPYRIS_PYTHON "Build the Python module lampyris (pybind11, NumPy) into build/python" ON)

# Every dependency is a Debian 12 package.
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(embree 3 REQUIRED)
find_package(Ceres REQUIRED)
find_package(OpenEXR REQUIRED)
find_package(ZLIB REQUIRED)  # the PNG previews (libs/trace raster.cpp)
find_package(NLopt REQUIRED)  # lampyris optimize (libs/run optimizer.cpp)
# Optional: with MPI, `mpirun -n N lampyris run` splits photons across ranks; without, one process.
set(MPI_CXX_SKIP_MPICXX ON)  # MPI's C API from C++, not the deprecated C++ bindings
find_package(MPI COMPONENTS CXX)
if(LAMPYRIS_CAD)
  find_package(OpenCASCADE REQUIRED)
  find_package(OpenMesh REQUIRED)
endif()

if(LAMPYRIS_PYTHON)
  # Debian's interpreter by default: python3-numpy and python3-pybind11 are installed for it,
  # not for a pyenv or venv python that may come first on PATH (-DPython3_EXECUTABLE=... to
  # choose another one that has both).
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the lampyris module is built for")
  endif()
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module NumPy)
  find_package(pybind11 CONFIG REQUIRED)  # after Python3: pybind11 then uses that interpreter
  # The libraries are linked into the module (a shared object) as well as into the command.
  # Without semantic interposition, calls between their own functions stay direct and
  # inlinable, as in the position-independent executables Debian's GCC builds by default.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options(-fno-semantic-interposition)
endif()

include(LampyrisWarnings)
include(LampyrisPch)

add_subdirectory(libs/core)
add_subdirectory(libs/yaml)
add_subdirectory(libs/photometry)
add_subdirectory(bsdf)
if(LAMPYRIS_CAD)
  add_subdirectory(cad)
endif()
add_subdirectory(libs/scene)
add_subdirectory(libs/trace)
add_subdirectory(libs/regulation)
add_subdirectory(libs/run)
add_subdirectory(apps)

if(LAMPYRIS_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(LampyrisTest)
  add_subdirectory(tests)
endif()
# After the tests: the module registers its pytest suite with CTest.
if(LAMPYRIS_PYTHON)
  add_subdirectory(python)
endif()
