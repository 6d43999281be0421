# The `lampyris` command: one cmd_<name>.cpp per subcommand, globbed, each self-registering,
# over the run pipeline libs/run (lampyris::run), which the Python module (python/) links too.
# The cmd_*.cpp stay in the executable: they register themselves through static objects, which
# a linker drops from a static library when nothing refers to them.
file(GLOB LAMPYRIS_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lampyris/*.cpp)
add_executable(lampyris ${LAMPYRIS_COMMAND_SOURCES})
target_link_libraries(lampyris PRIVATE lampyris::run lampyris::warnings)
if(TARGET lampyris_cad)  # import and info read STEP files themselves
  target_link_libraries(lampyris PRIVATE lampyris_cad)
endif()
# Small tools, each in its own folder with its own CMakeLists.txt.
file(GLOB TOOL_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/tools/*)
foreach(dir ${TOOL_DIRS})
  if(EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
