#include <cmath>
#include <cstdio>

#include "lights.h"

namespace lampyris::lights {

namespace {
constexpr double kMm2PerM2 = 1e6;
}

LedLight::LedLight(const Source& source)
    : source_(source),
      spectrum_(source.spectrum),
      die_{source.position, source.frame, source.emitterWidthMm, source.emitterHeightMm} {}

PhotonSample LedLight::sampleLe(Rng& rng) const {
  static const DirectionGuide unguided;  // built once, not per photon
  return sampleGuidedLe(rng, unguided);
}

PhotonSample LedLight::sampleGuidedLe(Rng& rng, const DirectionGuide& guide) const {
  const Source& s = source_;
  PhotonSample ph;
  double spectralWeight = 0;
  ph.nm = spectrum_.sample(rng.uniform(), &spectralWeight);
  const double ex = (rng.uniform() - 0.5) * s.emitterWidthMm, ey = (rng.uniform() - 0.5) * s.emitterHeightMm;
  ph.origin = s.position + s.frame.x * ex + s.frame.y * ey;
  double angularWeight = 0;
  const double a = rng.uniform(), b = rng.uniform();
  double u1 = 0, u2 = 0;
  const double guideWeight = guide.warp(a, b, u1, u2);
  ph.direction = normalize(s.frame.fromLocal(s.profile->sample(u1, u2, &angularWeight)));
  ph.lumens = s.fluxLm * angularWeight * spectralWeight * guideWeight;
  ph.guideCell = DirectionGuide::cellOf(u1, u2);
  return ph;
}

LightSample LedLight::sampleLi(const Vec3d& x, const LightNumbers& u) const {
  const Source& s = source_;
  const double ex = (u.u0 - 0.5) * s.emitterWidthMm, ey = (u.u1 - 0.5) * s.emitterHeightMm;
  const Vec3d y = s.position + s.frame.x * ex + s.frame.y * ey;
  LightSample out;
  double weightPerLumen = 0;
  out.nm = spectrum_.sample(u.u2, &weightPerLumen);
  const Vec3d d = y - x;
  out.distanceMm = length(d);
  if (!(out.distanceMm > 0)) return out;
  out.wiWorld = d / out.distanceMm;
  // A uniform point of the die: the illuminance it gives is Φ·density(ω)·cos θx/r² whatever A.
  const double density = s.profile->density(s.frame.toLocal(-out.wiWorld));
  out.weight = s.fluxLm * density * weightPerLumen * kMm2PerM2 / (out.distanceMm * out.distanceMm);
  return out;
}

double LedLight::pdfLi(const Vec3d& x, const Vec3d& wi) const {
  if (!(die_.area() > 0)) return 0;  // a point die: reached only by sampleLi's choice
  const auto c = die_.cross(x, wi, INFINITY);
  return c ? c->t * c->t / (die_.area() * std::abs(c->cosE)) : 0.0;
}

std::optional<Emission> LedLight::emittedAlong(const Vec3d& o, const Vec3d& dir, double tMax, double u) const {
  if (!(die_.area() > 0)) return std::nullopt;
  const auto c = die_.cross(o, dir, tMax);
  if (!c) return std::nullopt;
  const double density = source_.profile->density(source_.frame.toLocal(-dir));
  if (!(density > 0)) return std::nullopt;
  Emission e;
  double weightPerLumen = 0;
  e.nm = spectrum_.sample(u, &weightPerLumen);
  e.weight = source_.fluxLm * density / (die_.area() * std::abs(c->cosE)) * kMm2PerM2 * weightPerLumen;
  return e;
}

std::string LedLight::describe() const {
  char buf[160];
  std::snprintf(buf, sizeof buf, "source '%s': %s from a %.3g × %.3g mm die, direct light from the same die",
                source_.name.c_str(), source_.profile->toString().c_str(), source_.emitterWidthMm,
                source_.emitterHeightMm);
  return buf;
}

}  // namespace lampyris::lights
