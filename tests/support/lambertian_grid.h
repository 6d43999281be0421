#pragma once
// The exact far field of a scene's Lambertian LED(s) on the scene's intensity grid: the bin means
// of (Φ/π)·cos θ about the detector's axis (the LEDs look along it and are points seen from the
// far field), with the colour of the first source's spectrum and no noise.
#include <algorithm>
#include <numbers>

#include "far_field_exact.h"
#include "lampyris/core/cie.h"
#include "lampyris/scene/scene.h"

namespace lampyris::testing {

inline IntensityGrid lambertianGrid(const Scene& scene, double fluxLm) {
  IntensityGrid g = scene.intensity->grid;
  g.resize();
  const XYZ c = spectrumToXYZ(scene.sources[0].spectrum);
  for (int iv = 0; iv < g.v.count(); ++iv)
    for (int ih = 0; ih < g.h.count(); ++ih) {
      const size_t i = g.index(ih, iv);
      g.Y[i] = binAverage(g, scene.intensity->frame, ih, iv,
                          [&](const Vec3d& d) { return std::max(0.0, d.z) * fluxLm / std::numbers::pi; });
      g.X[i] = g.Y[i] * c.X / c.Y;
      g.Z[i] = g.Y[i] * c.Z / c.Y;
      g.relNoise[i] = 0;
    }
  g.chromaticitySigma = 0;
  return g;
}

}  // namespace lampyris::testing
