#pragma once
// Files a test writes: a fresh folder per test under the build tree, and text written into it.
#include <filesystem>
#include <fstream>
#include <string>

namespace lampyris::testing {

inline std::filesystem::path testDir(const std::string& name) {
  const auto d = std::filesystem::path(LAMPYRIS_BINARY_DIR) / "test-output" / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

inline std::string writeText(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p) << text;
  return p.string();
}

}  // namespace lampyris::testing
