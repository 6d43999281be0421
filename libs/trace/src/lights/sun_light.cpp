#include <cmath>
#include <cstdio>
#include <numbers>

#include "lights/lights.h"

namespace lampyris::lights {

namespace {
constexpr double kM2PerMm2 = 1e-6;
constexpr double kPi = std::numbers::pi;
}  // namespace

SunLight::SunLight(const Source& source, const Bounds3d& b)
    : source_(source),
      spectrum_(source.spectrum),
      cosHalfAngle_(std::cos(source.sun->angularDiameterDeg / 2 * kPi / 180)) {
  const Vec3d center = b.empty() ? Vec3d{0, 0, 0} : b.center();
  const double radius = b.empty() ? 0.0 : length(b.diagonal()) / 2;
  // The disk sits just outside the bounds' sphere; a photon crosses at most 2.02·radius of it
  // and drifts sideways by at most that times tan(δ/2).
  const double tanHalf = std::sqrt(1 - cosHalfAngle_ * cosHalfAngle_) / cosHalfAngle_;
  diskCenter_ = center - source.sun->direction * (1.01 * radius);
  diskRadiusMm_ = radius * (1 + 2.02 * tanHalf) * 1.001;
  fluxLm_ = source.sun->illuminanceLx * kPi * diskRadiusMm_ * diskRadiusMm_ * kM2PerMm2;
}

PhotonSample SunLight::sampleLe(const EmissionNumbers& u) const {
  PhotonSample ph;
  double spectralWeight = 0;
  ph.nm = spectrum_.sample(u.wavelength, &spectralWeight);
  const Vec2d p = sampleUniformDisk(u.point0, u.point1);
  ph.origin = diskCenter_ + (source_.frame.x * p.x + source_.frame.y * p.y) * diskRadiusMm_;
  ph.direction = normalize(source_.frame.fromLocal(sampleUniformCone(cosHalfAngle_, u.direction0, u.direction1)));
  ph.lumens = fluxLm_ * spectralWeight;
  return ph;
}

LightSample SunLight::sampleLi(const Vec3d&, const LightNumbers& u) const {
  LightSample out;
  double weightPerLumen = 0;
  out.nm = spectrum_.sample(u.u2, &weightPerLumen);
  out.wiWorld = -normalize(source_.frame.fromLocal(sampleUniformCone(cosHalfAngle_, u.u0, u.u1)));
  out.distanceMm = INFINITY;
  // Uniform in the cone, whose mean cos about its axis is (1 + cos(δ/2))/2: scaled so that a
  // plane facing the sun receives E[w·cos θx] = Eₙ, as the photons give it.
  out.weight = source_.sun->illuminanceLx * 2 / (1 + cosHalfAngle_) * weightPerLumen;
  return out;
}

std::optional<Emission> SunLight::emittedAlong(const Vec3d& o, const Vec3d& dir, double tMax, double u) const {
  if (!crossedBy(o, dir, tMax)) return std::nullopt;
  Emission e;
  double weightPerLumen = 0;
  e.nm = spectrum_.sample(u, &weightPerLumen);
  // A uniform disk of half-angle α gives Eₙ = L·π·sin²α at normal incidence.
  e.weight = source_.sun->illuminanceLx / (kPi * (1 - cosHalfAngle_ * cosHalfAngle_)) * weightPerLumen;
  return e;
}

std::string SunLight::describe() const {
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "source '%s': the sun, %.6g lx at normal incidence, %.3g° across; photons from a %.6g mm disk "
                "across the scene (%.6g lm)",
                source_.name.c_str(), source_.sun->illuminanceLx, source_.sun->angularDiameterDeg, 2 * diskRadiusMm_,
                fluxLm_);
  return buf;
}

}  // namespace lampyris::lights
