#include "lampyris/trace/emitter.h"

#include "lampyris/core/cie.h"

namespace lampyris {

namespace {
// ∫ S ȳ dλ by the midpoint rule on 0.05 nm: the same continuous integral whose estimate the
// wavelength sampler's weights are unbiased for.
double yIntegral(const Spectrum& s) {
  const double lo = s.isConstant() ? kCieMinNm : std::max(kCieMinNm, s.minNm());
  const double hi = s.isConstant() ? kCieMaxNm : std::min(kCieMaxNm, s.maxNm());
  const int n = std::max(1, int((hi - lo) / 0.05));
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    const double l = lo + (i + 0.5) * (hi - lo) / n;
    sum += s(l) * photopicV(l);
  }
  return sum * (hi - lo) / n;
}
}  // namespace

Emitter::Emitter(const Scene& scene) : scene_(scene) {
  std::vector<double> flux;
  for (const auto& s : scene.sources) {
    const bool ownWavelengths = s.rays && !s.rays->nm.empty();
    per_.push_back(ownWavelengths ? PerSource{} : PerSource{WavelengthSampler(s.spectrum), 1.0 / yIntegral(s.spectrum)});
    flux.push_back(s.fluxLm);
    totalFlux_ += s.fluxLm;
  }
  pick_ = Distribution1D(flux);
}

EmittedPhoton Emitter::emitRay(const Source& s, const PerSource& ps, const RaySource& rays, Rng& rng,
                               double photonsInPass, EmittedPhoton ph) const {
  int i = 0;
  rays.pick.sample(rng.uniform(), nullptr, &i);
  ph.origin = s.position + s.frame.fromLocal(rays.positionMm[size_t(i)]);
  ph.direction = normalize(s.frame.fromLocal(rays.direction[size_t(i)]));
  double spectralWeight = 1;
  if (rays.nm.empty()) {
    ph.nm = ps.wavelengths.sample(rng.uniform(), &spectralWeight);
    spectralWeight *= ps.inverseYIntegral;
  } else {
    ph.nm = rays.nm[size_t(i)];
    spectralWeight = 1.0 / rays.meanYbar;
  }
  ph.lumens = totalFlux_ / photonsInPass * spectralWeight;
  return ph;
}

EmittedPhoton Emitter::emit(Rng& rng, double photonsInPass) const {
  int index = 0;
  if (per_.size() > 1) pick_.sample(rng.uniform(), nullptr, &index);  // one source: no number spent
  const Source& s = scene_.sources[size_t(index)];
  const PerSource& ps = per_[size_t(index)];
  EmittedPhoton ph;
  ph.source = uint32_t(index);
  if (s.rays) return emitRay(s, ps, *s.rays, rng, photonsInPass, ph);
  double spectralWeight = 0;
  ph.nm = ps.wavelengths.sample(rng.uniform(), &spectralWeight);
  const double ex = (rng.uniform() - 0.5) * s.emitterWidthMm, ey = (rng.uniform() - 0.5) * s.emitterHeightMm;
  ph.origin = s.position + s.frame.x * ex + s.frame.y * ey;
  double angularWeight = 0;
  const double u1 = rng.uniform(), u2 = rng.uniform();
  ph.direction = normalize(s.frame.fromLocal(s.profile->sample(u1, u2, &angularWeight)));
  ph.lumens = totalFlux_ / photonsInPass * angularWeight * spectralWeight * ps.inverseYIntegral;
  return ph;
}

double Emitter::sampleWavelength(uint32_t source, double u, double* weightPerLumen) const {
  const PerSource& ps = per_[source];
  double spectralWeight = 0;
  const double nm = ps.wavelengths.sample(u, &spectralWeight);
  *weightPerLumen = spectralWeight * ps.inverseYIntegral;
  return nm;
}

}  // namespace lampyris
