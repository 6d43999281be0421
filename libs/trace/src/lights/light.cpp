#include "lampyris/trace/lights/light.h"

#include <algorithm>
#include <cassert>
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
  emphasise(std::vector<double>(lights_.size(), 1.0));
}

void LightSampler::emphasise(const std::vector<double>& emphasis) {
  assert(emphasis.size() == lights_.size() && "light sampler: one emphasis per light");
  std::vector<double> weight;
  double total = 0;
  for (size_t i = 0; i < lights_.size(); ++i) {
    weight.push_back(lights_[i]->fluxLm() * emphasis[i]);
    total += weight.back();
  }
  pick_ = Distribution1D(weight);
  probability_.clear();
  for (double w : weight) probability_.push_back(total > 0 ? w / total : 0.0);
}

}  // namespace lampyris
