#pragma once
// What an image needs (the run plan's part for one image): which method traces it, and
// whether it needs a photon pass and volume estimates.
//
//   method  Bidirectional : camera pass with visibility points + photon pass
//           BackwardOnly  : plain backward path tracing (shadow rays, dies hit by the paths)
//           ForwardOnly   : photons binned into pixels (orthographic images only)
//           Auto          : planImage chooses
#include <string>
#include <vector>

#include "lampyris/core/error.h"
#include "lampyris/trace/path/embree_scene.h"

namespace lampyris {

enum class ImageMethod { Auto, Bidirectional, BackwardOnly, ForwardOnly };
std::string toString(ImageMethod m);
// "auto" | "bidirectional" | "backward" | "forward" (the trace: method key).
Result<ImageMethod> imageMethodFromString(const std::string& s);

struct ImagePlan {
  ImageMethod method = ImageMethod::Bidirectional;
  bool photonPass = false, media = false;
  int samplesPerPixel = 1;         // camera samples per pixel and pass (stratified)
  std::vector<std::string> notes;  // one line each, for the console and run.json
};

// No photon pass when the camera sees only specular surfaces or when no light can reach what it
// sees after an interaction (then plain backward tracing finishes alone); no volume estimate
// without media.
ImagePlan planImage(const Scene& scene, const EmbreeScene& embree, const ImageDetector& image,
                    const IntensityDetector* frame, ImageMethod requested);

// A bidirectional illuminance receiver's plan (its camera is ImageCamera::forReceiver): a camera
// pass from its cells with a photon pass, or the shadow rays alone when nothing in the scene
// scatters light (every part absorbs, no medium: light can only arrive directly). Paths per
// cell and pass: `requestedSamples` when ≥ 1 (trace: samples_per_pixel), else the plan's choice:
// as many paths in a pass as it has photons (`photonsPerPass`), 16 to 1024 per cell.
ImagePlan planReceiver(const Scene& scene, const IlluminanceReceiver& receiver, int requestedSamples,
                       long photonsPerPass);

// Camera samples per pixel and pass: `requested` when ≥ 1, else the plan's choice (more where
// the camera pass alone carries the image, fewer where photons share the work), with a note.
void choosePixelSamples(ImagePlan& plan, int requested, const std::string& imageName);

}  // namespace lampyris
