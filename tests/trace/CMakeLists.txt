file(GLOB TRACE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
lampyris_test(test_trace SOURCES ${TRACE_TESTS} LIBS lampyris::trace lampyris::photometry lampyris::bsdf OpenEXR::OpenEXR ZLIB::ZLIB)
target_include_directories(test_trace PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
