# The `lampyris` command: one cmd_<name>.cpp per subcommand, globbed, each self-registering.
file(GLOB LAMPYRIS_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lampyris/*.cpp)
add_executable(lampyris ${LAMPYRIS_APP_SOURCES})
target_link_libraries(lampyris PRIVATE lampyris::warnings lampyris::core lampyris::photometry lampyris::bsdf yaml-cpp)  # yaml-cpp: run.json is JSON, a YAML subset
if(MPI_CXX_FOUND)  # the same binary runs as one process without mpirun
  target_link_libraries(lampyris PRIVATE MPI::MPI_CXX)
  target_compile_definitions(lampyris PRIVATE LAMPYRIS_HAVE_MPI=1)
endif()
foreach(lib lampyris_scene lampyris_trace lampyris_regulation lampyris_cad)
  if(TARGET ${lib})
    target_link_libraries(lampyris PRIVATE ${lib})
  endif()
endforeach()
# Small tools, each in its own folder with its own CMakeLists.txt.
file(GLOB TOOL_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/tools/*)
foreach(dir ${TOOL_DIRS})
  if(EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
