#pragma once
// One vertex of a path: what a surface or a medium does to it. The photon walk (importance
// transport, one wavelength) and the camera pass (radiance transport, a throughput per spectral
// node) are loops over these same steps:
//   - the dielectrics a path is inside (MediumStack), entered and left at transmissions;
//   - free flight in a scattering medium (exponential distance) and Henyey–Greenstein scattering;
//   - the BSDF sampled at a surface, with the flat-normal redo when a shading normal sends a
//     reflection through the surface or a transmission back;
//   - Russian roulette, from one setting.
// Directions are world space unless named *Local; wo points away from the surface.
#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>

#include "lampyris/core/frame.h"
#include "lampyris/core/rng.h"
#include "lampyris/core/sampling.h"
#include "lampyris/core/sobol.h"
#include "lampyris/trace/path/spectral_nodes.h"
#include "lampyris/trace/path/surface_hit.h"

namespace lampyris {

// The dielectrics a path is inside, innermost last.
class MediumStack {
 public:
  [[nodiscard]] bool empty() const { return size_ == 0; }
  [[nodiscard]] uint32_t top() const { return items_[size_t(size_ - 1)]; }
  void push(uint32_t m) {
    if (size_ < int(items_.size())) items_[size_t(size_++)] = m;
  }
  void pop(uint32_t m) {  // leave m (normally the top)
    for (int i = size_ - 1; i >= 0; --i)
      if (items_[size_t(i)] == m) {
        for (int j = i; j < size_ - 1; ++j) items_[size_t(j)] = items_[size_t(j + 1)];
        --size_;
        return;
      }
  }

 private:
  std::array<uint32_t, 8> items_{};
  int size_ = 0;
};

struct WalkSettings {
  int maxBounces = 1000;
  int rouletteAfter = 3;        // bounces before Russian roulette may stop a path
  double rouletteBelow = 0.25;  // throughput (relative to the path's start) under which it does
  double rouletteFloor = 0.1;   // the least survival probability (rouletteFactor)
};

// Russian roulette at `bounce` for a path at `level` of its starting throughput: 1 when it does
// not apply, 0 when the path stops, else the factor 1/p a survivor is scaled by, so the
// estimate stays unbiased. A path survives with p = level/below, brought back to below, but
// never with less than rouletteFloor: without the floor a path at ρ⁴ of its start (four
// reflections at ρ = 0.05) would survive once in 40 000 at 40 000 times its weight, and a run's
// tallies (and their spread) would hold almost none of that light, understating its error; with
// it a survivor carries at most 1/rouletteFloor times its weight, so its light is sampled as
// often as it matters.
// `Random` is Rng (photons) or PathSampler (camera paths): anything with uniform().
template <typename Random>
double rouletteFactor(const WalkSettings& ws, int bounce, double level, Random& rng) {
  if (bounce < ws.rouletteAfter || !(level < ws.rouletteBelow)) return 1.0;
  const double p = std::max(level / ws.rouletteBelow, ws.rouletteFloor);
  if (rng.uniform() >= p) return 0.0;
  return 1.0 / p;
}

// A path that starts in free space (an LED, a camera) and whose first ray `h` leaves a
// dielectric solid through its surface (along its outward normal) started inside that solid: an
// overmoulded LED, a camera inside a lens. Pushes it (the innermost solid only).
void enterSolidLeftByFirstRay(const Scene& scene, const EmbreeScene& embree, const RayHit& h, const Vec3d& dir,
                              MediumStack& media);

// A transmission through a dielectric's surface: entered when wo was outside, else left.
inline void crossInterface(MediumStack& media, const Material& mat, const SurfaceHit& hit, const Vec3d& wo,
                           unsigned flags) {
  if (!mat.isDielectric || !(flags & kTransmission)) return;
  if (dot(wo, hit.ng) > 0)
    media.push(hit.material);  // came from outside: now inside
  else
    media.pop(hit.material);
}

// Free flight toward a surface `toSurfaceMm` away (INFINITY: none) in medium m: the length
// flown and whether it ends in a scattering event before the surface (one number drawn when
// the medium scatters, none otherwise).
struct Flight {
  double lengthMm;
  bool scatters;
};
template <typename Random>
Flight flyThroughMedium(const Medium& m, double toSurfaceMm, Random& rng) {
  if (!m.scatters()) return {toSurfaceMm, false};
  const double flight = sampleExponential(m.scatteringPerMm, rng.uniform());
  return flight < toSurfaceMm ? Flight{flight, true} : Flight{toSurfaceMm, false};
}

// The direction after a Henyey–Greenstein scattering of a path travelling along `dir` (two
// numbers). The phase function is symmetric, so camera paths, which run against the light,
// sample it the same way.
template <typename Random>
Vec3d scatterInMedium(const Vec3d& dir, double g, Random& rng) {
  const double u1 = rng.uniform(), u2 = rng.uniform();
  return normalize(Frame::fromZ(dir).fromLocal(sampleHenyeyGreenstein(g, u1, u2)));
}

// What a surface does to a path: the new direction, the sampled lobe's weight (f·|cos|/pdf,
// or the specular lobe's reflectance/transmittance) and flags. Mirrors and smooth dielectrics
// are followed in world space (no frame; a dielectric draws one number, a mirror none); other
// BSDFs sample in the interaction frame with three numbers.
struct SurfaceScatter {
  Vec3d wi;
  double weight = 0;
  unsigned flags = 0;
};
// How a scatter was sampled, for the camera pass, which needs the lobe's weight at other
// wavelengths (lobeWeightAt): wo and the interface normal (specular, world) or the frame and
// the local directions (BSDF), and the numbers drawn.
struct ScatterRecord {
  bool specularInterface = false;
  Vec3d wo, n;
  Frame frame;
  Vec3d woLocal, wiLocal;
  double pdf = 0;
  double uLobe = 0, u1 = 0, u2 = 0;
};
// False when the surface absorbs the path (no lobe, or a zero weight); `out` is then undefined.
// `record` (optional) receives how it sampled.
// Defined for Random = Rng and PathSampler.
template <typename Random>
bool scatterAtSurface(const SurfaceHit& hit, const Material& mat, const Vec3d& wo, double nm, TransportMode mode,
                      Random& rng, SurfaceScatter& out, ScatterRecord* record = nullptr);

// The weight of the lobe a scatter chose, at another wavelength: eval·|cos|/pdf for a
// non-specular lobe; for a specular one the same lobe sampled again with the same numbers (0 if
// the lobe changes; the direction is the sampled wavelength's: dispersion's angular spread is
// ignored).
double lobeWeightAt(const SurfaceScatter& s, const ScatterRecord& how, const Material& mat, double nm,
                    TransportMode mode);
// lobeWeightAt at every node for a smooth dielectric's sampled lobe, from the material's index
// there (`iorAtNodes`, at the same wavelengths): at each node the lobe the same number uLobe
// chooses there (reflection if uLobe < F(λk), always under total internal reflection), its
// weight 1 (1/η(λk)² for a refraction in radiance mode), 0 where that lobe is not the sampled one.
SpectralTable dielectricLobeWeights(const SurfaceScatter& s, const ScatterRecord& how, const SpectralTable& iorAtNodes,
                                    TransportMode mode);

// A smooth dielectric's two lobes followed at once (a camera path's splitting): each lobe's
// direction and flags as scatterAtSurface gives them at nm when it chooses that lobe, and its
// share at each node λk: F(λk) for the reflection, (1 − F(λk))·(1/η(λk)² for radiance) for the
// refraction, so the two branches together carry the expectation of one sampled choice.
struct SplitLobes {
  SurfaceScatter reflected, refracted;
  Vec3d n;  // the normal the reflection used (ScatterRecord::n)
  SpectralValues reflectedShare{}, refractedShare{};
};
// `iorAtNodes`: the material's index at the nodes. False (out undefined) when the material is no
// dielectric interface or only one lobe is left at nm (total internal reflection, grazing).
bool splitDielectric(const SurfaceHit& hit, const Material& mat, const Vec3d& wo, double nm,
                     const SpectralTable& iorAtNodes, TransportMode mode, SplitLobes& out);

// The BSDF frame at a hit: shading normal, unless it disagrees with the geometric one about
// which side wo is on (grazing hits on coarse meshes); z faces wo on two-sided surfaces.
Frame interactionFrame(const SurfaceHit& hit, const Vec3d& woWorld, bool twoSided, bool* flipped);

}  // namespace lampyris
