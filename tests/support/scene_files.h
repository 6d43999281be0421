#pragma once
// Scene files written inline in a test, through the real loader.
#include <gtest/gtest.h>

#include <filesystem>
#include <optional>
#include <string>

#include "lampyris/scene/scene.h"
#include "test_dir.h"

namespace lampyris::testing {

// Loads `yaml` written to dir/scene.yaml; a load error fails the test and gives no scene.
inline std::optional<Scene> loadInlineScene(const std::filesystem::path& dir, const std::string& yaml) {
  auto scene = loadScene(writeText(dir / "scene.yaml", yaml));
  if (!scene) {
    ADD_FAILURE() << scene.error().toString();
    return std::nullopt;
  }
  return std::move(*scene);
}

}  // namespace lampyris::testing
