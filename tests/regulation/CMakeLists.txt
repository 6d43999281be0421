# Unit tests of the regulation library (no binary needed), and the `lampyris check` tests that
# run the built command (their own executable, so a broken app build does not hide the others).
# The table-driven suite runs as one process (hundreds of tiny cases) and may not skip; tests
# that can skip (the Chromium rendering) are in test_regulation_report, one CTest entry each,
# so a skip shows in ctest's summary.
lampyris_test(test_regulation
  SOURCES test_tables.cpp test_values.cpp test_color.cpp test_mapping.cpp test_errors.cpp test_refused_values.cpp grid_maker.cpp
  LIBS lampyris::regulation yaml-cpp ONE_PROCESS)
lampyris_test(test_regulation_report
  SOURCES test_report.cpp test_report_chromium.cpp grid_maker.cpp
  LIBS lampyris::regulation yaml-cpp)
target_compile_definitions(test_regulation_report PRIVATE CHROMIUM_PATH="/usr/bin/chromium")
# A lamp's functions: ratios between them, the night condition, "D" lamps with one lamp failed,
# the not-checked entries the lamp covers, and the lamp's report.
lampyris_test(test_regulation_lamp
  SOURCES test_ratio.cpp test_lamp.cpp test_report_unchanged.cpp test_lamp_report.cpp grid_maker.cpp
  LIBS lampyris::regulation yaml-cpp)
if(TARGET lampyris)
  lampyris_test(test_regulation_cli SOURCES test_cli.cpp grid_maker.cpp LIBS lampyris::regulation lampyris::photometry yaml-cpp)
  add_dependencies(test_regulation_cli lampyris)
  target_compile_definitions(test_regulation_cli PRIVATE LAMPYRIS_EXE="$<TARGET_FILE:lampyris>")
endif()
