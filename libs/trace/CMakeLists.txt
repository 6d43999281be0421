# One folder per concept under src/ and include/lampyris/trace/ (lights, path, far_field, images,
# receivers, output); a folder's private headers are included as "folder/name.h".
file(GLOB_RECURSE TRACE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(lampyris_trace ${TRACE_SOURCES})
lampyris_precompile(lampyris_trace)
target_include_directories(lampyris_trace PUBLIC include PRIVATE src)
# Only libs/trace includes Embree: the other libraries and the apps see the tracer's own types.
target_link_libraries(lampyris_trace PUBLIC lampyris::scene TBB::tbb PRIVATE embree OpenEXR::OpenEXR ZLIB::ZLIB lampyris::warnings)
add_library(lampyris::trace ALIAS lampyris_trace)
