#pragma once
// Generated parts to STEP (`lampyris design`, and the best design of `lampyris optimize`): each
// generated part of `scene` as DIR/<name>.step, and the scene file (`sceneText`, the text the
// scene was loaded from) as DIR/<sceneFile> with every other file it names pointed at from DIR
// and, with `replaceGenerated`, each `generate:` item replaced by a `step:` item of its file (its
// material on every face, the generated item's tessellation, so the mesh is the same).
#include <filesystem>
#include <string>

#include "lampyris/core/error.h"
#include "lampyris/scene/scene.h"

namespace lampyris::app {

struct DesignFiles {
  std::string sceneFile = "scene.yaml";
  bool replaceGenerated = true;
  std::string header;  // a comment line at the top of the written scene ("" for none)
};

Status writeDesign(const Scene& scene, const std::string& sceneText, const std::filesystem::path& outDir,
                   const DesignFiles& files = {});

// The part's name as a file name: letters, digits, '-', '_' and '.' kept, the rest '_'.
std::string designFileStem(const std::string& name);

}  // namespace lampyris::app
