# The YAML reader (libs/yaml) and the scene loader on their own, without tracing.
lampyris_test(test_scene SOURCES test_yaml_reader.cpp test_scene_keys.cpp test_trace_settings.cpp
              LIBS lampyris::scene lampyris::yaml)
