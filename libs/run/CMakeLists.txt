# The run pipeline (libs/run/README.md): stages, their runner, checkpoints, MPI, run.json, a
# scene's regulation. The `lampyris` command (apps/) and the Python module (python/) link it.
file(GLOB RUN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(lampyris_run STATIC ${RUN_SOURCES})
lampyris_precompile(lampyris_run)
target_include_directories(lampyris_run PUBLIC include PRIVATE src)
target_link_libraries(lampyris_run PUBLIC lampyris::core lampyris::photometry lampyris::bsdf lampyris::scene lampyris::trace
                      lampyris::regulation yaml-cpp  # yaml-cpp: run.json is JSON, a YAML subset
                      NLopt::nlopt  # lampyris optimize
                      PRIVATE lampyris::warnings)
if(MPI_CXX_FOUND)  # the same binary runs as one process without mpirun
  target_link_libraries(lampyris_run PRIVATE MPI::MPI_CXX)
  target_compile_definitions(lampyris_run PRIVATE LAMPYRIS_HAVE_MPI=1)
endif()
add_library(lampyris::run ALIAS lampyris_run)
