// Scene files (docs/scene-file.md, YAML): loadScene either refuses the text or returns a
// scene whose parts, materials and sources are consistent. The input is written beside a few
// small files (scene_assets/: an IES and a EULUMDAT file, a spectrum, an OBJ and an STL mesh)
// so that inputs naming them reach the file-reading paths of the loader.
#include <cmath>
#include <string>

#include "fuzz_input.h"
#include "lampyris/scene/scene.h"

namespace {

bool finite(const lampyris::Vec3d& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

void checkScene(const lampyris::Scene& scene) {
  using lampyris::fuzz::contractBroken;
  for (const auto& part : scene.parts) {
    if (part.triangleMaterial.size() != part.triangles.size())
      contractBroken("part '" + part.name + "': one material per triangle expected");
    if (!part.normals.empty() && part.normals.size() != part.positions.size())
      contractBroken("part '" + part.name + "': normals and positions differ in count");
    for (const auto& t : part.triangles)
      for (uint32_t i : t)
        if (i >= part.positions.size()) contractBroken("part '" + part.name + "': triangle index out of range");
    for (uint32_t m : part.triangleMaterial)
      if (m >= scene.materials.size()) contractBroken("part '" + part.name + "': material index out of range");
    for (const auto& p : part.positions)
      if (!finite(p)) contractBroken("part '" + part.name + "': a non-finite vertex");
  }
  for (const auto& s : scene.sources) {
    if (!finite(s.position) || !(std::isfinite(s.fluxLm) && s.fluxLm >= 0))
      contractBroken("source '" + s.name + "': non-finite position or flux");
    if (!s.profile && !s.rays) contractBroken("source '" + s.name + "': neither an emission profile nor rays");
    if (!s.profile) continue;
    double weight = 0;
    const lampyris::Vec3d d = s.profile->sample(0.3, 0.7, &weight);
    if (!finite(d) || !(std::isfinite(weight) && weight >= 0))
      contractBroken("source '" + s.name + "': a non-finite emitted direction or weight");
  }
  (void)scene.bounds();
  (void)scene.totalFluxLm();
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  lampyris::fuzz::copyAssets("scene_assets");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  auto scene = lampyris::loadScene(lampyris::fuzz::writeInput(data, size, "scene.yaml"));
  lampyris::fuzz::note(scene);
  if (scene) checkScene(*scene);
  return 0;
}
