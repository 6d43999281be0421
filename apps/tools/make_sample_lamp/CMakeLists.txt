# make_sample_lamp [--rear-combination] OUT.step: builds a sample lamp with OpenCASCADE
# (data/lamps/rear-lamp/, data/lamps/rear-combination/).
if(TARGET lampyris_cad)
  add_executable(make_sample_lamp main.cpp sample_parts.cpp rear_lamp.cpp rear_combination.cpp)
  target_link_libraries(make_sample_lamp PRIVATE lampyris::cad lampyris::warnings TKBO TKPrim TKTopAlgo TKShHealing)
endif()
