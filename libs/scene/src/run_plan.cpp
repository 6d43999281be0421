#include "lampyris/scene/run_plan.h"

#include <cstdio>

namespace lampyris {

RunPlan planRun(const Scene& scene) {
  RunPlan p;
  p.farField = scene.intensity.has_value();
  p.cameraPass = !scene.images.empty();
  for (const auto& m : scene.materials) p.media = p.media || m->medium.scatters();
  bool diffuse = false;
  for (const auto& m : scene.materials) diffuse = diffuse || (m->bsdf && !m->bsdf->isSpecularOnly());
  p.photonPass = p.cameraPass && diffuse;
  p.method = scene.trace.method == "auto" ? "forward" : scene.trace.method;
  size_t triangles = 0;
  for (const auto& part : scene.parts) triangles += part.triangles.size();
  char flux[32];
  std::snprintf(flux, sizeof flux, "%.6g lm", scene.totalFluxLm());
  p.notes.push_back(std::to_string(scene.parts.size()) + " parts, " + std::to_string(triangles) + " triangles, " +
                    std::to_string(scene.sources.size()) + " sources, " + flux);
  if (p.farField) {
    const auto& g = scene.intensity->grid;
    p.notes.push_back("far field: forward photon tracing into " + std::to_string(g.h.count()) + " x " +
                      std::to_string(g.v.count()) + " bins (" + toString(g.convention) + ")");
  } else {
    p.notes.push_back("no intensity detector: no far field");
  }
  if (!scene.illuminance.empty())
    p.notes.push_back(std::to_string(scene.illuminance.size()) +
                      " illuminance receiver(s): forward photons binned where their flights cross them, or "
                      "bidirectionally from their cells (each receiver's method is noted as its stage starts)");
  if (scene.partIrradiance) {
    char patch[40];
    std::snprintf(patch, sizeof patch, "%g mm", scene.partIrradiance->patchMm);
    p.notes.push_back("part irradiance on " + std::to_string(scene.partIrradiance->parts.size()) +
                      " part(s): the same forward photons' absorption, in patches about " + patch + " across");
  }
  if (p.cameraPass) p.notes.push_back(std::to_string(scene.images.size()) + " image(s) requested: camera pass");
  p.notes.push_back(p.media ? "scattering media present: volume interactions on"
                            : "no scattering medium: no volume estimate");
  return p;
}

std::string describe(const RunPlan& plan) {
  std::string s = "run plan:\n";
  for (const auto& n : plan.notes) s += "  - " + n + "\n";
  return s;
}

}  // namespace lampyris
