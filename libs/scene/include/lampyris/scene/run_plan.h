#pragma once
// What a scene needs computed, decided before tracing and printed: the tracer skips the rest.
#include <string>
#include <vector>

#include "lampyris/scene/scene.h"

namespace lampyris {

struct RunPlan {
  bool farField = false;           // forward photons binned into the intensity grid
  bool cameraPass = false;         // images requested
  bool photonPass = false;         // images whose camera paths end on non-specular surfaces
  bool media = false;              // a scattering medium somewhere
  std::string method;              // the method actually used
  std::vector<std::string> notes;  // one line each, for the console and run.json
};

RunPlan planRun(const Scene& scene);
std::string describe(const RunPlan& plan);

}  // namespace lampyris
