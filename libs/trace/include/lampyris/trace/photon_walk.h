#pragma once
// One photon's random walk through the scene, shared by the far-field forward tracer and the
// photon pass of the bidirectional tracer. The caller's Visitor sees what it needs:
//   void onEscape(const Vec3d& dirWorld, double throughput);      // left the scene
//   void onSurface(const SurfaceHit&, const Vec3d& woWorld, double throughput, int bounce);
//        // at every non-specular-capable surface vertex, before scattering (photon pass)
//   void onEnd(PhotonEnd why, double throughput);                 // absorbed / limit / roulette
// and, only if the Visitor declares them (the bidirectional photon pass does):
//   void onMediumSegment(const Vec3d& from, const Vec3d& dir, double length, double throughput,
//                        uint32_t medium, int bounce);  // a free flight inside a scattering
//        // medium, throughput at its start (before the absorption along it)
//   void onBsdfSample(unsigned lobeFlags);   // the lobe chosen at the last onSurface vertex
//   void onAbsorbed(double throughputLost);  // optional: flux taken by a surface or a medium
// Energy bookkeeping: absorption is reported where it happens (the part of the throughput a
// BSDF or a medium keeps); a Russian-roulette kill absorbs nothing in expectation (survivors
// carry it), so onEnd(Roulette) is not a loss; onEnd(Absorbed) is the full throughput.
// Interactions: each surface samples its BSDF once (reflect, transmit or absorb by its
// weights); inside a dielectric Beer–Lambert absorption weights the path, and a scattering
// medium samples free flights with a Henyey–Greenstein phase function. A photon emitted inside
// a dielectric solid starts inside it (enterSolidLeftByFirstRay).
#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include "lampyris/core/frame.h"
#include "lampyris/core/rng.h"
#include "lampyris/trace/surface_hit.h"

namespace lampyris {

enum class PhotonEnd { Escaped, Absorbed, BounceLimit, Roulette, Leaked };

// Henyey–Greenstein: sample cos θ between the incoming travel direction and the new one.
double sampleHenyeyGreensteinCos(double g, double u);
double henyeyGreenstein(double cosTheta, double g);  // per sr

// A stack of the dielectrics the photon is inside (innermost last).
class MediumStack {
 public:
  [[nodiscard]] bool empty() const { return size_ == 0; }
  [[nodiscard]] uint32_t top() const { return items_[size_t(size_ - 1)]; }
  void push(uint32_t m) { if (size_ < int(items_.size())) items_[size_t(size_++)] = m; }
  void pop(uint32_t m) {  // leave m (normally the top)
    for (int i = size_ - 1; i >= 0; --i)
      if (items_[size_t(i)] == m) { for (int j = i; j < size_ - 1; ++j) items_[size_t(j)] = items_[size_t(j + 1)]; --size_; return; }
  }

 private:
  std::array<uint32_t, 8> items_{};
  int size_ = 0;
};

struct WalkSettings {
  int maxBounces = 1000;
  int rouletteAfter = 3;          // bounces before Russian roulette may stop a path
  double rouletteBelow = 0.25;    // throughput under which it does
};

// A path that starts in free space (an LED, a camera) and whose first ray `h` leaves a
// dielectric solid through its surface (along its outward normal) started inside that solid: an
// overmoulded LED, a camera inside a lens. Pushes it (the innermost solid only).
inline void enterSolidLeftByFirstRay(const Scene& scene, const EmbreeScene& embree, const RayHit& h, const Vec3d& dir,
                                     MediumStack& media) {
  if (!h.hit || !media.empty()) return;
  const TriangleRecord& first = embree.triangle(h.part, h.triangle);
  if (scene.materials[first.material]->isDielectric && dot(dir, first.ng) > 0) media.push(first.material);
}

// What a surface does to a photon (importance transport): the new direction (world), the
// weight (the lobe's f·cos/pdf) and the lobe; nothing when it absorbs it. Mirrors and smooth
// dielectrics are followed in world space (no frame; a dielectric draws one number, a mirror
// none); other BSDFs sample in the interaction frame with three numbers. Either way the
// geometric surface decides the side: a reflection must stay on wo's side of the triangle, a
// transmission cross it, or the interaction is redone on the flat normal with the same numbers.
struct Scattered {
  Vec3d wi;
  double weight;
  unsigned flags;
};
std::optional<Scattered> scatterAtSurface(const SurfaceHit& hit, const Material& mat, const Vec3d& wo, double nm, Rng& rng);

// Chooses the BSDF frame: shading normal, unless it disagrees with the geometric one about
// which side wo is on (grazing hits on coarse meshes); z faces the material's front.
Frame interactionFrame(const SurfaceHit& hit, const Vec3d& woWorld, bool twoSided, bool* flipped);

template <typename Visitor>
void walkPhoton(const Scene& scene, const EmbreeScene& embree, Rng& rng, Vec3d origin, Vec3d dir, double nm,
                const WalkSettings& ws, Visitor& visitor) {
  double throughput = 1.0;
  MediumStack media;
  // The absorption coefficient of the medium the photon is in, at its wavelength: looked up
  // when the photon enters another medium, not at every segment inside one.
  uint32_t absorptionOf = UINT32_MAX;
  double absorptionPerMm = 0;
  Vec3f o(origin);
  bool fromSurface = false;
  SurfaceHit last;
  for (int bounce = 0;; ++bounce) {
    if (bounce >= ws.maxBounces) { visitor.onEnd(PhotonEnd::BounceLimit, throughput); return; }
    if (fromSurface) o = spawnOrigin(last, dir);
    const RayHit h = embree.intersect(o, Vec3f(dir));
    if (bounce == 0) enterSolidLeftByFirstRay(scene, embree, h, dir, media);
    // Inside a dielectric: absorption along the segment, and free flights in a scattering medium.
    if (!media.empty()) {
      const Material& inside = *scene.materials[media.top()];
      if (absorptionOf != media.top()) { absorptionOf = media.top(); absorptionPerMm = inside.medium.absorptionPerMm(nm); }
      const double segment = h.hit ? h.t : double(INFINITY);
      if (inside.medium.scatters()) {
        const double flight = -std::log(1 - rng.uniform()) / inside.medium.scatteringPerMm;
        if constexpr (requires { visitor.onMediumSegment(origin, dir, 0.0, 0.0, 0u, 0); })
          visitor.onMediumSegment(Vec3d(o), dir, std::min(flight, segment), throughput, media.top(), bounce);
        if (flight < segment) {
          const double kept = std::exp(-absorptionPerMm * flight);
          if constexpr (requires { visitor.onAbsorbed(0.0); }) visitor.onAbsorbed(throughput * (1 - kept));
          throughput *= kept;
          origin = Vec3d(o) + dir * flight;
          const double cosT = sampleHenyeyGreensteinCos(inside.medium.g, rng.uniform());
          const double phi = 2 * 3.14159265358979323846 * rng.uniform();
          const double sinT = std::sqrt(std::max(0.0, 1 - cosT * cosT));
          dir = normalize(Frame::fromZ(dir).fromLocal({sinT * std::cos(phi), sinT * std::sin(phi), cosT}));
          o = Vec3f(origin);
          fromSurface = false;
          visitor.onMediumScatter(origin, dir, throughput, media.top());
          continue;
        }
      }
      if (h.hit) {
        const double kept = std::exp(-absorptionPerMm * h.t);
        if constexpr (requires { visitor.onAbsorbed(0.0); }) visitor.onAbsorbed(throughput * (1 - kept));
        throughput *= kept;
      }
    }
    if (!h.hit) {
      if (media.empty()) visitor.onEscape(dir, throughput);
      else visitor.onEnd(PhotonEnd::Leaked, throughput);  // left "inside" a solid: an open or misoriented part
      return;
    }
    last = makeSurfaceHit(scene, embree, h);
    const Material& mat = *scene.materials[last.material];
    const Vec3d wo = -dir;
    visitor.onSurface(last, wo, throughput, bounce);
    if (mat.absorbs()) { visitor.onEnd(PhotonEnd::Absorbed, throughput); return; }
    const auto s = scatterAtSurface(last, mat, wo, nm, rng);
    if (!s) { visitor.onEnd(PhotonEnd::Absorbed, throughput); return; }
    if constexpr (requires { visitor.onBsdfSample(0u); }) visitor.onBsdfSample(s->flags);
    if constexpr (requires { visitor.onAbsorbed(0.0); }) visitor.onAbsorbed(throughput * (1 - s->weight));
    throughput *= s->weight;
    if (mat.isDielectric && (s->flags & kTransmission)) {
      if (dot(wo, last.ng) > 0) media.push(last.material);  // came from outside: now inside
      else media.pop(last.material);
    }
    if (bounce >= ws.rouletteAfter && throughput < ws.rouletteBelow) {
      const double survive = throughput / ws.rouletteBelow;
      if (rng.uniform() >= survive) { visitor.onEnd(PhotonEnd::Roulette, throughput); return; }
      throughput = ws.rouletteBelow;
    }
    dir = normalize(s->wi);
    fromSurface = true;
  }
}

}  // namespace lampyris
