#pragma once
// Loads an inline scene and renders one of its images with fixed passes (tests only).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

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

// Renders the image once per seed (options(k) for k = 0 … seeds − 1) and returns the observed
// spread of the pixels between the runs over the standard error each run predicts from its own
// passes, pooled over the pixels (sum of variances): 1 when the predicted noise is honest.
inline double spreadOverPredictedNoise(const LoadedScene& s, const ImageDetector& img, int seeds,
                                       const std::function<ImageOptions(int)>& options) {
  std::vector<double> sum, sum2, predictedVar;
  for (int k = 0; k < seeds; ++k) {
    const auto r = render(s, img, options(k));
    sum.resize(r.Y.size(), 0);
    sum2.resize(r.Y.size(), 0);
    predictedVar.resize(r.Y.size(), 0);
    for (size_t i = 0; i < r.Y.size(); ++i) {
      sum[i] += r.Y[i];
      sum2[i] += r.Y[i] * r.Y[i];
      predictedVar[i] += std::pow(r.relNoise[i] * r.Y[i], 2) / seeds;
    }
  }
  double observed = 0, predicted = 0;
  for (size_t i = 0; i < sum.size(); ++i) {
    const double mean = sum[i] / seeds;
    observed += std::max(0.0, (sum2[i] - seeds * mean * mean) / (seeds - 1));
    predicted += predictedVar[i];
  }
  return predicted > 0 ? std::sqrt(observed / predicted) : double(INFINITY);
}

}  // namespace lampyris::testing
