#pragma once
// The BSDF interface. Conventions, fixed for every model:
// - Directions are in the local shading frame: z is the surface normal on the side the
//   material's "front" faces (for a dielectric: the outward normal of the solid). wo and wi
//   both point away from the surface; wi on the other side of z means transmission.
// - eval() returns f(wo, wi) in 1/sr WITHOUT the |cos θi| factor.
// - sample() draws wi given wo and returns weight = f·|cos θi| / pdf; pdf is per steradian
//   (0 and flags & Specular for delta lobes, whose weight is their reflectance/transmittance).
//   A failed sample (no lobe, absorbed, below the horizon) returns std::nullopt.
// - Everything is per wavelength (nm): one wavelength per path.
// - TransportMode (pbrt's naming): `Radiance` for paths traced from a camera, `Importance` for
//   photons traced from the sources (they carry flux). Refraction scales the weight by 1/η²
//   for Radiance paths only: radiance is compressed into the denser medium, flux is not.
#include <memory>
#include <optional>
#include <string>

#include "lampyris/core/vec.h"

namespace lampyris {

enum class TransportMode { Radiance, Importance };

enum BsdfFlags : unsigned {
  kReflection = 1u,
  kTransmission = 2u,
  kDiffuse = 4u,
  kGlossy = 8u,
  kSpecular = 16u,
};

struct BsdfSample {
  Vec3d wi;            // local frame
  double weight = 0;   // f·|cos θi|/pdf (for specular: the lobe's reflectance/transmittance)
  double pdf = 0;      // per steradian; 0 for specular lobes
  unsigned flags = 0;  // the sampled lobe
  double eta = 1;      // relative index crossed (n_to / n_from) for transmission, else 1
};

class Spectrum;

// A smooth interface whose one or two delta lobes a tracer may follow in world space, without a
// local frame or random numbers it does not need: a mirror (reflectance spectrum) or a smooth
// dielectric (index spectrum, Fresnel choice between reflection and refraction).
struct SpecularInterface {
  enum class Kind { Mirror, Dielectric } kind;
  const Spectrum* spectrum;  // reflectance (Mirror) or index of refraction (Dielectric)
};

// The lobes of a SpecularInterface about the unit normal n, in any frame (wo and the sampled
// direction point away from the surface; n on either side): a mirror reflects with its
// reflectance; a dielectric reflects with probability F (uLobe < F, weight 1) and refracts
// otherwise (weight 1; 1/η² for radiance). Mirror::sample and SmoothDielectric::sample are this
// about their frame's z; the photon walk calls it in world space. Nothing when wo lies in the surface.
std::optional<BsdfSample> sampleSpecularInterface(const SpecularInterface& si, const Vec3d& wo, const Vec3d& n,
                                                  double nm, double uLobe, TransportMode mode);

class Bsdf {
 public:
  Bsdf() = default;
  Bsdf(const Bsdf&) = delete;  // specular_ points into the model's own members
  Bsdf& operator=(const Bsdf&) = delete;
  virtual ~Bsdf() = default;
  // Set only by the models that are exactly one SpecularInterface; sample() gives the same lobes.
  // A member, not a virtual call: the photon walk asks at every hit.
  [[nodiscard]] const SpecularInterface* specularInterface() const { return specular_ ? &*specular_ : nullptr; }
  [[nodiscard]] virtual double eval(const Vec3d& wo, const Vec3d& wi, double nm, TransportMode mode) const = 0;
  // uLobe chooses the lobe, u1/u2 the direction.
  [[nodiscard]] virtual std::optional<BsdfSample> sample(const Vec3d& wo, double nm, double uLobe, double u1, double u2,
                                                         TransportMode mode) const = 0;
  [[nodiscard]] virtual double pdf(const Vec3d& wo, const Vec3d& wi, double nm, TransportMode mode) const = 0;
  // Union of the lobes this BSDF can sample.
  [[nodiscard]] virtual unsigned flags() const = 0;
  [[nodiscard]] virtual std::string toString() const = 0;
  [[nodiscard]] bool isSpecularOnly() const { return (flags() & (kDiffuse | kGlossy)) == 0; }

 protected:
  std::optional<SpecularInterface> specular_;  // its spectrum is the model's own member
};

inline double cosTheta(const Vec3d& w) { return w.z; }
inline double absCosTheta(const Vec3d& w) { return w.z < 0 ? -w.z : w.z; }
inline bool sameHemisphere(const Vec3d& a, const Vec3d& b) { return a.z * b.z > 0; }

}  // namespace lampyris
