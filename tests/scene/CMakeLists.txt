# The YAML reader (libs/yaml) and what the scene library builds from a scene file (geometry,
# transforms, sources and their emission profiles), checked on the built Scene, without tracing.
file(GLOB SCENE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
lampyris_test(test_scene SOURCES ${SCENE_TESTS} LIBS lampyris::scene lampyris::yaml)
target_include_directories(test_scene PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
