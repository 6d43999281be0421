#pragma once
// Helpers shared by the CAD tests: paths, a scratch directory, finding parts by name.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "lampyris/cad/import.h"

namespace lampyris::cad::testing {

inline std::string sampleLampPath() { return std::string(LAMPYRIS_SOURCE_DIR) + "/data/lamps/rear-lamp/lamp.step"; }
inline std::string realStepDir() { return std::string(LAMPYRIS_TEST_DATA_DIR) + "/real/step"; }

// A fresh directory under the build tree for one test.
inline std::string scratchDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(LAMPYRIS_BINARY_DIR) / "test-scratch" / "cad" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

inline const Part* findPart(const Model& m, const std::string& name) {
  for (const Part& p : m.parts)
    if (p.name == name) return &p;
  return nullptr;
}

inline ImportOptions uncached(double chordalMm, double angularDeg) {
  ImportOptions o;
  o.tessellation = {chordalMm, angularDeg};
  o.useCache = false;
  return o;
}

}  // namespace lampyris::cad::testing
