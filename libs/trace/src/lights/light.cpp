#include "lampyris/trace/lights/light.h"

#include <algorithm>
#include <cmath>

#include "lampyris/core/cie.h"
#include "lights/lights.h"

namespace lampyris {

SpectralEmission::SpectralEmission(const Spectrum& spectrum) : sampler_(spectrum) {
  const double y = luminousIntegral(spectrum);
  inverseYIntegral_ = y > 0 ? 1.0 / y : 0.0;
}

double SpectralEmission::sample(double u, double* weightPerLumen) const {
  double weight = 0;
  const double nm = sampler_.sample(u, &weight);
  *weightPerLumen = weight * inverseYIntegral_;
  return nm;
}

std::unique_ptr<Light> makeLight(const Source& source, const LightContext& context) {
  if (source.sun) return std::make_unique<lights::SunLight>(source, context.sceneBounds);
  if (source.rays) return std::make_unique<lights::RayFileLight>(source);
  return std::make_unique<lights::FlatEmitterLight>(source);
}

LightSampler::LightSampler(const Scene& scene) {
  std::vector<double> flux;
  const LightContext context{scene.bounds()};
  for (const auto& s : scene.sources) {
    lights_.push_back(makeLight(s, context));
    flux.push_back(lights_.back()->fluxLm());
    totalFlux_ += flux.back();
    if (lights_.back()->hasArea()) emitters_.push_back({lights_.back().get(), lights_.back()->emittingBall()});
  }
  anyArea_ = !emitters_.empty();
  pick_ = Distribution1D(flux);
  for (double f : flux) probability_.push_back(totalFlux_ > 0 ? f / totalFlux_ : 0.0);
}

}  // namespace lampyris
