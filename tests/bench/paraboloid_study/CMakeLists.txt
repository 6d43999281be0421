# paraboloid_study: on-axis intensity of a STEP paraboloid reflector with
# a small source at its focus against geometric optics, for chordal tolerances 0.1 → 0.001 mm,
# with and without CAD normals. A study program: it prints a table and asserts nothing.
if(TARGET lampyris_cad)
  add_executable(paraboloid_study paraboloid_study.cpp)
  target_link_libraries(paraboloid_study PRIVATE lampyris::trace lampyris::cad lampyris::warnings)
endif()
