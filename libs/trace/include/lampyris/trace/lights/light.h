#pragma once
// The sources as the tracer sees them: one interface for the photons and for the camera pass's
// direct light (after pbrt-v4's Light). Lengths in mm, flux in lm, luminance in cd/m².
//
// Every estimate carries one wavelength and a luminous weight w: the XYZ it adds is w·cmf(nm).
//  - sampleLe: a photon leaving the light, from five uniform numbers (EmissionNumbers), as
//    sampleLi takes three. E[w·cmf(nm)] over photons is the light's XYZ flux (lm), so a pass of
//    N photons gives each photon w/N (the LightSampler divides by N and by the probability of
//    having picked this light).
//  - sampleLi: a point y of the light seen from x, for a shadow ray, from three uniform
//    numbers (so camera paths can stratify them). w is such that the XYZ
//    luminance a surface at x reflects toward the camera is w·f(ωo, ωi)·|cos θx|·cmf(nm) per
//    unit BSDF f (1/sr): E[w·|cos θx|·cmf] is the illuminance at x (lx) when nothing occludes.
//    w is zero when the light does not shine toward x.
//  - emittedAlong: the luminance (w: cd/m² per cmf) of the light's emitting area crossed by the
//    open segment [o, o + tMax·dir), seen along −dir, its wavelength from the number u: LED
//    dies are not geometry, rays cross them. Nothing when the segment misses it.
// Lights are immutable after construction and safe to share between threads.
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lampyris/core/rng.h"
#include "lampyris/core/sampling.h"
#include "lampyris/core/sobol.h"
#include "lampyris/core/spectrum.h"
#include "lampyris/scene/scene.h"
#include "lampyris/trace/lights/direction_guide.h"

namespace lampyris {

struct PhotonSample {
  Vec3d origin, direction;
  double nm = 0;
  double lumens = 0;   // luminous weight: the photon carries lumens·cmf(nm)
  uint32_t light = 0;  // index of the light in the sampler (= the scene's source index)
  int guideCell = -1;  // the cell of its direction numbers (DirectionGuide::cellOf); -1: not guidable
};

struct LightSample {
  Vec3d wiWorld;  // from x toward the light point, unit
  double distanceMm = 0;
  double nm = 0;
  double weight = 0;  // see the header comment; zero: no light toward x
};

struct LightNumbers {
  double u0 = 0, u1 = 0, u2 = 0;
};

// The numbers of one photon's emission, in the order they are drawn: its wavelength, its point on
// the emitter, its direction (a ray file picks its ray with `point0`).
struct EmissionNumbers {
  double wavelength = 0, point0 = 0, point1 = 0, direction0 = 0, direction1 = 0;
};
template <typename Random>
EmissionNumbers drawEmissionNumbers(Random& rng) {
  EmissionNumbers u;
  u.wavelength = rng.uniform();
  u.point0 = rng.uniform();
  u.point1 = rng.uniform();
  u.direction0 = rng.uniform();
  u.direction1 = rng.uniform();
  return u;
}

struct Emission {
  double nm = 0;
  double weight = 0;  // luminance = weight·cmf(nm), cd/m²
};

// A ball about a light's emitting area (centre and radius, mm; an infinite radius: no bound, as
// the sun's), so that a camera segment far from every die costs a few multiplications per light.
struct EmittingBall {
  Vec3d center;
  double radiusMm = INFINITY;
  // False only when the open segment [o, o + tMax·dir) certainly misses the ball: its nearest
  // point lies beyond the radius by more than the float error of that test and of crossedBy
  // (1e-9 of the coordinates' scale; `invDirLength2` = 1/|dir|²).
  [[nodiscard]] bool reachedBy(const Vec3d& o, const Vec3d& dir, double invDirLength2, double tMax) const {
    const Vec3d v = center - o;
    double t = dot(v, dir) * invDirLength2;
    t = t < 0 ? 0 : (t > tMax ? tMax : t);
    const Vec3d d = v - dir * t;
    const double slack = 1e-9 * (std::abs(center.x) + std::abs(center.y) + std::abs(center.z) + std::abs(v.x) +
                                 std::abs(v.y) + std::abs(v.z) + radiusMm);
    const double reach = radiusMm + slack;
    return !(dot(d, d) > reach * reach);
  }
};

// A source's spectrum as a wavelength sampler whose weights give, per lumen, the XYZ the
// light carries: E[weight·cmf(nm)] = XYZ of one lumen of that spectrum.
class SpectralEmission {
 public:
  SpectralEmission() = default;
  explicit SpectralEmission(const Spectrum& spectrum);
  double sample(double u, double* weightPerLumen) const;

 private:
  WavelengthSampler sampler_;
  double inverseYIntegral_ = 0;  // 1 / ∫ S ȳ dλ
};

class Light {
 public:
  virtual ~Light() = default;
  [[nodiscard]] virtual double fluxLm() const = 0;
  // The scene source's name.
  [[nodiscard]] virtual const std::string& name() const = 0;
  [[nodiscard]] virtual PhotonSample sampleLe(const EmissionNumbers& u) const = 0;
  // A photon whose two direction numbers follow `guide` (its weight divided by the guide's
  // density) and which names their cell; lights whose photons are not warped from two numbers
  // (ray files, the sun) draw as sampleLe does.
  [[nodiscard]] virtual PhotonSample sampleGuidedLe(const EmissionNumbers& u, const DirectionGuide&) const {
    return sampleLe(u);
  }
  [[nodiscard]] virtual LightSample sampleLi(const Vec3d& x, const LightNumbers& u) const = 0;
  [[nodiscard]] virtual std::optional<Emission> emittedAlong(const Vec3d& o, const Vec3d& dir, double tMax,
                                                             double u) const = 0;
  // Does the segment cross the emitting area (would emittedAlong find it, its profile aside)?
  [[nodiscard]] virtual bool crossedBy(const Vec3d& o, const Vec3d& dir, double tMax) const = 0;
  // Does emittedAlong ever find anything (an emitting area a camera ray can cross)?
  [[nodiscard]] virtual bool hasArea() const = 0;
  // A ball that holds every point where crossedBy finds the light (default: no bound).
  [[nodiscard]] virtual EmittingBall emittingBall() const { return {}; }
  // For the run plan: how photons and direct light sample this light.
  [[nodiscard]] virtual std::string describe() const = 0;
};

// What a light may need of the scene it is in: the sun's photons start on a disk across the
// whole scene (as pbrt's Light::Preprocess(bounds)).
struct LightContext {
  Bounds3d sceneBounds;
};

// The light for a scene source, of any kind (LED with a profile, emitting surface, ray file,
// the sun).
std::unique_ptr<Light> makeLight(const Source& source, const LightContext& context);

// Picks lights in proportion to their flux, for photons and shadow rays alike. A scene with one
// light spends no random number on the choice.
class LightSampler final {
 public:
  explicit LightSampler(const Scene& scene);
  [[nodiscard]] double totalFluxLm() const { return totalFlux_; }
  [[nodiscard]] size_t size() const { return lights_.size(); }
  [[nodiscard]] const Light& light(size_t i) const { return *lights_[i]; }
  // A photon of a pass of `photonsInPass`: its lumens already divided by the pass size and the
  // choice's probability, so a pass sums to the total flux.
  // With `guides` (one per light), photons follow them (sampleGuidedLe).
  [[nodiscard]] PhotonSample sampleLe(Rng& rng, double photonsInPass,
                                      const std::vector<DirectionGuide>* guides = nullptr) const {
    double p = 1;
    const size_t i = pick(rng, &p);
    const EmissionNumbers u = drawEmissionNumbers(rng);
    PhotonSample ph = guides ? lights_[i]->sampleGuidedLe(u, (*guides)[i]) : lights_[i]->sampleLe(u);
    ph.lumens /= p * photonsInPass;
    ph.light = uint32_t(i);
    return ph;
  }
  // A shadow-ray sample toward x from a light chosen by flux (one number when there are
  // several lights, then three), its weight divided by the choice's probability.
  template <typename Random>
  [[nodiscard]] LightSample sampleLi(const Vec3d& x, Random& rng) const {
    double p = 1;
    const size_t i = pick(rng, &p);
    const LightNumbers u{rng.uniform(), rng.uniform(), rng.uniform()};
    LightSample s = lights_[i]->sampleLi(x, u);
    s.weight /= p;
    return s;
  }
  // f(const Emission&) for every light whose emitting area the segment crosses, each with a
  // wavelength of its own: one number per light crossed, none for those missed, so that a camera
  // path's stratified numbers go to the decisions it takes (its lobes, the dies it sees).
  template <typename Random, typename F>
  void forEachEmission(const Vec3d& o, const Vec3d& dir, double tMax, Random& rng, F&& f) const {
    if (!anyArea_) return;
    const double invDirLength2 = 1 / dot(dir, dir);
    for (const Emitter& l : emitters_)
      if (l.ball.reachedBy(o, dir, invDirLength2, tMax) && l.light->crossedBy(o, dir, tMax))
        if (const auto e = l.light->emittedAlong(o, dir, tMax, rng.uniform())) f(*e);
  }
  [[nodiscard]] bool anyArea() const { return anyArea_; }
  // From now on photons (sampleLe) and shadow rays (sampleLi) pick light i with probability ∝
  // flux_i · emphasis[i] (> 0 where the flux is) instead of ∝ flux_i. Every estimate stays
  // unbiased (a sample is divided by its probability); the noise moves between the lights.
  void emphasise(const std::vector<double>& emphasis);

 private:
  template <typename Random>
  [[nodiscard]] size_t pick(Random& rng, double* probability) const {
    if (lights_.size() == 1) {
      *probability = 1;
      return 0;
    }
    int index = 0;
    pick_.sample(rng.uniform(), nullptr, &index);
    *probability = probability_[size_t(index)];
    return size_t(index);
  }
  std::vector<std::unique_ptr<Light>> lights_;
  // The lights with an emitting area, in the lights' order, each with its ball.
  struct Emitter {
    const Light* light;
    EmittingBall ball;
  };
  std::vector<Emitter> emitters_;
  Distribution1D pick_;
  std::vector<double> probability_;
  double totalFlux_ = 0;
  bool anyArea_ = false;
};

}  // namespace lampyris
