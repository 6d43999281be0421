#pragma once
// The light kinds behind makeLight (light.h). Each is built from a scene Source.
#include "lampyris/trace/lights/light.h"

namespace lampyris::lights {

// A flat emitter that rays cross without being stopped (an LED die, an emitting surface):
// centre, frame (z the normal), width along x and height along y, in world mm; a disk is the
// ellipse inscribed in them.
struct FlatEmitter {
  Vec3d center;
  Frame frame;
  double width = 0, height = 0;
  EmitterShape shape = EmitterShape::Rectangle;
  [[nodiscard]] double area() const;
  // A point of it, uniform in area, from two uniform numbers.
  [[nodiscard]] Vec3d point(double u0, double u1) const;
  // Where the open segment [o, o + tMax·dir) crosses it: the distance t and cos θ between dir
  // and the normal; nothing when it misses.
  struct Crossing {
    double t, cosE;
  };
  [[nodiscard]] std::optional<Crossing> cross(const Vec3d& o, const Vec3d& dir, double tMax) const;
  // The ball about its centre through its corners: every crossing lies in it.
  [[nodiscard]] EmittingBall ball() const { return {center, 0.5 * std::hypot(width, height)}; }
};

// An LED die (a point when its size is zero) or an emitting surface (type: surface): a flat
// emitter in the source's frame, every point of which emits with the source's angular profile.
// Radiance L(ω) = Φ·density(ω)/(A·cos θe); a surface's profile is zero behind it, so it shines
// from its front only. Photons and direct light start at uniform points of it.
class FlatEmitterLight final : public Light {
 public:
  explicit FlatEmitterLight(const Source& source);
  double fluxLm() const override { return source_.fluxLm; }
  const std::string& name() const override { return source_.name; }
  PhotonSample sampleLe(const EmissionNumbers& u) const override;
  PhotonSample sampleGuidedLe(const EmissionNumbers& u, const DirectionGuide& guide) const override;
  LightSample sampleLi(const Vec3d& x, const LightNumbers& u) const override;
  std::optional<Emission> emittedAlong(const Vec3d& o, const Vec3d& dir, double tMax, double u) const override;
  bool crossedBy(const Vec3d& o, const Vec3d& dir, double tMax) const override {
    return hasArea() && emitter_.cross(o, dir, tMax).has_value();
  }
  bool hasArea() const override { return emitter_.area() > 0; }
  EmittingBall emittingBall() const override { return emitter_.ball(); }
  std::string describe() const override;

 private:
  const Source& source_;
  SpectralEmission spectrum_;
  FlatEmitter emitter_;
};

// A ray file (TM-25, LightTools, Zemax, Speos). Photons are its rays as measured, picked in
// proportion to their flux. Direct light uses a model built from the same rays, separable in
// position and direction: L(y, ω) = Φ·p(y)·p(ω), with p(y) the rays' origins (picked by flux)
// and p(ω) their direction histogram (bins of equal solid angle about the source axis,
// interpolated between bin centres). It has the rays' positions and, to the histogram's
// resolution, their intensity distribution; it differs from the rays only where a point sees
// the source from closer than the source's size. A camera sees the rays' footprint across the
// axis (or `emitter_mm` when given) as a uniform die.
class RayFileLight final : public Light {
 public:
  explicit RayFileLight(const Source& source);
  double fluxLm() const override { return source_.fluxLm; }
  const std::string& name() const override { return source_.name; }
  PhotonSample sampleLe(const EmissionNumbers& u) const override;
  LightSample sampleLi(const Vec3d& x, const LightNumbers& u) const override;
  std::optional<Emission> emittedAlong(const Vec3d& o, const Vec3d& dir, double tMax, double u) const override;
  bool crossedBy(const Vec3d& o, const Vec3d& dir, double tMax) const override {
    return hasArea() && footprint_.cross(o, dir, tMax).has_value();
  }
  bool hasArea() const override { return footprint_.area() > 0; }
  EmittingBall emittingBall() const override { return footprint_.ball(); }
  std::string describe() const override;
  // Relative intensity of the direction histogram (per sr, integrates to 1), source frame.
  [[nodiscard]] double directionDensity(const Vec3d& dirLocal) const;

 private:
  [[nodiscard]] int binOf(const Vec3d& dirLocal) const;
  [[nodiscard]] double interpolated(const Vec3d& dirLocal) const;
  void normalizeInterpolation();
  double wavelength(int ray, double u, double* weightPerLumen) const;
  const Source& source_;
  const RaySource& rays_;
  SpectralEmission spectrum_;
  int thetaBins_ = 0, phiBins_ = 0;
  std::vector<double> density_;  // per bin, per sr
  double scale_ = 1;             // normalises the interpolated histogram
  FlatEmitter footprint_;
};

// The sun: a disk of uniform luminance and angular diameter δ, seen alike from every point of
// the scene. Photons start at uniform points of a disk facing the sunlight, upstream of the
// scene's bounds and wide enough that every point in them receives the whole cone, in directions
// uniform within the cone (half-angle δ/2 about `direction`); its flux is Eₙ times the disk's
// area, so a plane facing the sun inside the bounds receives Eₙ. Direct light draws a direction
// within the cone, at no finite distance. A camera ray that leaves the scene within the cone
// (straight or through mirrors and glass) sees the disk's luminance L = Eₙ / (π sin²(δ/2)).
class SunLight final : public Light {
 public:
  SunLight(const Source& source, const Bounds3d& sceneBounds);
  double fluxLm() const override { return fluxLm_; }
  const std::string& name() const override { return source_.name; }
  PhotonSample sampleLe(const EmissionNumbers& u) const override;
  LightSample sampleLi(const Vec3d& x, const LightNumbers& u) const override;
  std::optional<Emission> emittedAlong(const Vec3d& o, const Vec3d& dir, double tMax, double u) const override;
  // A ray that leaves the scene (no hit) within the disk's cone.
  bool crossedBy(const Vec3d&, const Vec3d& dir, double tMax) const override {
    return !std::isfinite(tMax) && dot(-dir, source_.frame.z) >= cosHalfAngle_;
  }
  bool hasArea() const override { return true; }  // seen at no finite distance
  std::string describe() const override;
  [[nodiscard]] double diskRadiusMm() const { return diskRadiusMm_; }

 private:
  const Source& source_;
  SpectralEmission spectrum_;
  Vec3d diskCenter_;
  double diskRadiusMm_ = 0, cosHalfAngle_ = 1, fluxLm_ = 0;
};

}  // namespace lampyris::lights
