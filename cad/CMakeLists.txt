# lampyris::cad — STEP import through OpenCASCADE XCAF, tessellation with CAD normals, mesh
# checks (OpenMesh), a tessellation cache. OpenCASCADE's config defines plain TK* targets with no
# include directories, so the include folder is added here, as SYSTEM to keep its warnings out.
file(GLOB CAD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(lampyris_cad ${CAD_SOURCES})
lampyris_precompile(lampyris_cad)
target_include_directories(lampyris_cad PUBLIC include PRIVATE src)
target_include_directories(lampyris_cad SYSTEM PUBLIC ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(lampyris_cad
  PUBLIC lampyris::core
         TKernel TKMath TKG3d TKGeomBase TKBRep TKTopAlgo TKPrim TKBO TKShHealing TKMesh
         TKGeomAlgo TKOffset TKLCAF TKCAF TKXSBase TKSTEP TKSTEPBase TKXCAF TKXDESTEP
  PRIVATE OpenMeshCore lampyris::warnings)
add_library(lampyris::cad ALIAS lampyris_cad)
