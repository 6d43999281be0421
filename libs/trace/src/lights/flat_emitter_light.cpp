#include <cmath>
#include <cstdio>
#include <numbers>

#include "lights/lights.h"

namespace lampyris::lights {

namespace {
constexpr double kMm2PerM2 = 1e6;
constexpr double kPi = std::numbers::pi;
}  // namespace

double FlatEmitter::area() const { return shape == EmitterShape::Disk ? kPi / 4 * width * height : width * height; }

Vec3d FlatEmitter::point(double u0, double u1) const {
  if (shape == EmitterShape::Disk) {
    const Vec2d p = sampleUniformDisk(u0, u1);
    return center + frame.x * (p.x * width / 2) + frame.y * (p.y * height / 2);
  }
  const double ex = (u0 - 0.5) * width, ey = (u1 - 0.5) * height;
  return center + frame.x * ex + frame.y * ey;
}

std::optional<FlatEmitter::Crossing> FlatEmitter::cross(const Vec3d& o, const Vec3d& dir, double tMax) const {
  const double cosE = dot(dir, frame.z);
  if (cosE == 0) return std::nullopt;
  const double t = dot(center - o, frame.z) / cosE;
  if (!(t > 0 && t < tMax)) return std::nullopt;
  const Vec3d q = o + dir * t - center;
  const double a = dot(q, frame.x), b = dot(q, frame.y);
  if (shape == EmitterShape::Rectangle) {
    if (std::abs(a) > width / 2 || std::abs(b) > height / 2) return std::nullopt;
  } else if (!(std::pow(a / (width / 2), 2) + std::pow(b / (height / 2), 2) <= 1)) {
    return std::nullopt;
  }
  return Crossing{t, cosE};
}

FlatEmitterLight::FlatEmitterLight(const Source& source)
    : source_(source),
      spectrum_(source.spectrum),
      emitter_{source.position, source.frame, source.emitterWidthMm, source.emitterHeightMm, source.emitterShape} {}

PhotonSample FlatEmitterLight::sampleLe(const EmissionNumbers& u) const {
  static const DirectionGuide unguided;  // built once, not per photon
  return sampleGuidedLe(u, unguided);
}

PhotonSample FlatEmitterLight::sampleGuidedLe(const EmissionNumbers& u, const DirectionGuide& guide) const {
  const Source& s = source_;
  PhotonSample ph;
  double spectralWeight = 0;
  ph.nm = spectrum_.sample(u.wavelength, &spectralWeight);
  ph.origin = emitter_.point(u.point0, u.point1);
  double angularWeight = 0;
  double u1 = 0, u2 = 0;
  const double guideWeight = guide.warp(u.direction0, u.direction1, u1, u2);
  ph.direction = normalize(s.frame.fromLocal(s.profile->sample(u1, u2, &angularWeight)));
  ph.lumens = s.fluxLm * angularWeight * spectralWeight * guideWeight;
  ph.guideCell = DirectionGuide::cellOf(u1, u2);
  return ph;
}

LightSample FlatEmitterLight::sampleLi(const Vec3d& x, const LightNumbers& u) const {
  const Source& s = source_;
  const Vec3d y = emitter_.point(u.u0, u.u1);
  LightSample out;
  double weightPerLumen = 0;
  out.nm = spectrum_.sample(u.u2, &weightPerLumen);
  const Vec3d d = y - x;
  out.distanceMm = length(d);
  if (!(out.distanceMm > 0)) return out;
  out.wiWorld = d / out.distanceMm;
  // A uniform point of the emitter: the illuminance it gives is Φ·density(ω)·cos θx/r² whatever A.
  const double density = s.profile->density(s.frame.toLocal(-out.wiWorld));
  out.weight = s.fluxLm * density * weightPerLumen * kMm2PerM2 / (out.distanceMm * out.distanceMm);
  return out;
}

std::optional<Emission> FlatEmitterLight::emittedAlong(const Vec3d& o, const Vec3d& dir, double tMax, double u) const {
  if (!(emitter_.area() > 0)) return std::nullopt;
  const auto c = emitter_.cross(o, dir, tMax);
  if (!c) return std::nullopt;
  const double density = source_.profile->density(source_.frame.toLocal(-dir));
  if (!(density > 0)) return std::nullopt;
  Emission e;
  double weightPerLumen = 0;
  e.nm = spectrum_.sample(u, &weightPerLumen);
  e.weight = source_.fluxLm * density / (emitter_.area() * std::abs(c->cosE)) * kMm2PerM2 * weightPerLumen;
  return e;
}

std::string FlatEmitterLight::describe() const {
  const Source& s = source_;
  char buf[320];
  if (!s.surface) {
    std::snprintf(buf, sizeof buf, "source '%s': %s from a %.3g × %.3g mm die, direct light from the same die",
                  s.name.c_str(), s.profile->toString().c_str(), s.emitterWidthMm, s.emitterHeightMm);
    return buf;
  }
  char outline[80];
  if (s.emitterShape == EmitterShape::Disk)
    std::snprintf(outline, sizeof outline, "disk of %.4g mm diameter", s.emitterWidthMm);
  else
    std::snprintf(outline, sizeof outline, "rectangle %.4g × %.4g mm", s.emitterWidthMm, s.emitterHeightMm);
  std::snprintf(buf, sizeof buf,
                "source '%s': emitting %s (%.4g mm²), %s, %.6g cd/m² along its normal, %.6g lm; front side only, "
                "rays cross it; photons and direct light from uniform points of it",
                s.name.c_str(), outline, emitter_.area(), s.profile->toString().c_str(), s.luminanceAlongAxisCdM2(),
                s.fluxLm);
  return buf;
}

}  // namespace lampyris::lights
