#pragma once
// Loads an inline scene and renders one of its images with fixed passes (tests only).
#include <gtest/gtest.h>

#include "lampyris/trace/image_render.h"
#include "trace_harness.h"

namespace lampyris::testing {

inline ImageOptions fixedPasses(ImageMethod method, long passes, long photons, int spp, uint64_t seed = 1) {
  ImageOptions o;
  o.method = method;
  o.minPasses = o.maxPasses = passes;
  o.photonsPerPass = photons;
  o.samplesPerPixel = spp;
  o.targetNoise = 1e-9;
  o.maxSeconds = 1e9;
  o.seed = seed;
  return o;
}

inline ImageResult render(const LoadedScene& s, const ImageDetector& img, const ImageOptions& o) {
  const IntensityDetector* frame = s.scene.intensity ? &*s.scene.intensity : nullptr;
  auto r = renderImage(s.scene, *s.embree, img, frame, o);
  if (!r) {
    ADD_FAILURE() << r.error().toString();
    return {};
  }
  return std::move(*r);
}

}  // namespace lampyris::testing
