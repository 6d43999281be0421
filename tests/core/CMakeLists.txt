lampyris_test(test_core SOURCES test_rng.cpp test_guided_search.cpp test_sampling.cpp test_statistics.cpp test_cie.cpp test_display_colour.cpp test_transform.cpp test_json_writer.cpp
  LIBS lampyris::core)
