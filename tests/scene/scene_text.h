#pragma once
// Scene files written from text for the loader tests, and the line of a piece of text in them.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "lampyris/scene/scene.h"

namespace lampyris::testing {

inline Result<Scene> loadSceneText(const std::string& name, const std::string& yaml) {
  const auto dir = std::filesystem::path(LAMPYRIS_BINARY_DIR) / "test-output" / "scene" / name;
  std::filesystem::create_directories(dir);
  const auto path = dir / "scene.yaml";
  std::ofstream(path) << yaml;
  return loadScene(path.string());
}

// 1-based line of the first occurrence of `what` in `text` (0 when absent).
inline int lineOf(const std::string& text, const std::string& what) {
  const auto at = text.find(what);
  if (at == std::string::npos) return 0;
  return int(std::count(text.begin(), text.begin() + long(at), '\n')) + 1;
}

// `text` with the first `from` replaced by `to` (unchanged when absent: the caller checks).
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

}  // namespace lampyris::testing
