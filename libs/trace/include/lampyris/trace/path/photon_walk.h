#pragma once
// One photon's random walk through the scene. The photon engine (photon_engine.h) is its only
// caller; each detector's Visitor sees what it needs:
//   void onEscape(const Vec3d& dirWorld, double throughput);      // left the scene
//   void onSurface(const SurfaceHit&, const Vec3d& woWorld, double throughput, int bounce);
//        // at every non-specular-capable surface vertex, before scattering (photon pass)
//   void onMediumScatter(const Vec3d& at, const Vec3d& dir, double throughput, uint32_t medium);
//   void onEnd(PhotonEnd why, double throughput);                 // absorbed / limit / roulette
// and, only if the Visitor declares them (the concepts below):
//   void onMediumSegment(const Vec3d& from, const Vec3d& dir, double length, double throughput,
//                        uint32_t medium, int bounce);  // a free flight inside a scattering
//        // medium, throughput at its start (before the absorption along it)
//   void onBsdfSample(unsigned lobeFlags);   // the lobe chosen at the last onSurface vertex
//   void onAbsorbed(double throughputLost);  // optional: flux taken by a surface or a medium
//   void onAbsorbedAt(const SurfaceHit& where, double throughputLost);  // optional: the same
//        // losses with the surface they belong to: a surface's own, and a dielectric's bulk
//        // absorption along a flight given to the surface the flight ends on (or, when it ends
//        // scattering in the medium, the one it left); bulk loss before any surface is not given
//   void onSegment(const Vec3d& from, const Vec3d& dir, double lengthMm, double throughput);
//        // every free flight, to the surface hit, the scattering event or INFINITY (escaped),
//        // throughput at its start (illuminance receivers, which block nothing)
// Energy bookkeeping: absorption is reported where it happens (the part of the throughput a
// BSDF or a medium keeps); a Russian-roulette kill absorbs nothing in expectation (survivors
// carry it), so onEnd(Roulette) is not a loss; onEnd(Absorbed) is the full throughput.
// Interactions: each surface samples its BSDF once (reflect, transmit or absorb by its
// weights); inside a dielectric Beer–Lambert absorption weights the path, and a scattering
// medium samples free flights with a Henyey–Greenstein phase function. A photon emitted inside
// a dielectric solid starts inside it (enterSolidLeftByFirstRay).
#include <cmath>
#include <cstdint>
#include <limits>

#include "lampyris/trace/path/path_vertex.h"

namespace lampyris {

enum class PhotonEnd { Escaped, Absorbed, BounceLimit, Roulette, Leaked };

// The calls every visitor answers; the optional ones below are made only when declared.
template <typename V>
concept PhotonVisitor = requires(V& v, const Vec3d& d, const SurfaceHit& h) {
  v.onEscape(d, 0.0);
  v.onSurface(h, d, 0.0, 0);
  v.onMediumScatter(d, d, 0.0, 0u);
  v.onEnd(PhotonEnd::Escaped, 0.0);
};
template <typename V>
concept SeesSegments = requires(V& v) {
  v.onSegment(Vec3d{}, Vec3d{}, 0.0, 0.0);
};
template <typename V>
concept SeesMediumSegments = requires(V& v) {
  v.onMediumSegment(Vec3d{}, Vec3d{}, 0.0, 0.0, 0u, 0);
};
template <typename V>
concept SeesBsdfSamples = requires(V& v) {
  v.onBsdfSample(0u);
};
template <typename V>
concept SeesAbsorption = requires(V& v) {
  v.onAbsorbed(0.0);
};
template <typename V>
concept LocatesAbsorption = requires(V& v, const SurfaceHit& h) {
  v.onAbsorbedAt(h, 0.0);
};

namespace walk_detail {

// One walk's state; each step is a flight to the next event and what happens there.
template <typename Visitor>
class PhotonWalk {
 public:
  PhotonWalk(const Scene& scene, const EmbreeScene& embree, Rng& rng, const WalkSettings& ws, Visitor& visitor,
             Vec3d origin, Vec3d dir, double nm)
      : scene_(scene),
        embree_(embree),
        rng_(rng),
        ws_(ws),
        visitor_(visitor),
        origin_(origin),
        dir_(dir),
        nm_(nm),
        o_(origin) {}

  void run() {
    for (int bounce = 0;; ++bounce) {
      if (bounce >= ws_.maxBounces) {
        visitor_.onEnd(PhotonEnd::BounceLimit, throughput_);
        return;
      }
      if (!step(bounce)) return;
    }
  }

 private:
  enum class FlightEnd { ScatteredInMedium, ReachedSurface };

  // One flight and its event; false when the photon's walk is over.
  bool step(int bounce) {
    if (fromSurface_) o_ = spawnOrigin(last_, dir_);
    const RayHit h = embree_.intersect(o_, Vec3f(dir_));
    if (bounce == 0) enterSolidLeftByFirstRay(scene_, embree_, h, dir_, media_);
    throughputAtStart_ = throughput_;
    bulkLost_ = 0;
    if (!media_.empty() && flyThroughMedium(h, bounce) == FlightEnd::ScatteredInMedium) return true;
    reportSegment(h.hit ? double(h.t) : double(INFINITY));
    if (!h.hit) {
      if (media_.empty())
        visitor_.onEscape(dir_, throughput_);
      else
        visitor_.onEnd(PhotonEnd::Leaked, throughput_);  // left "inside" a solid: an open or misoriented part
      return false;
    }
    return scatterAt(h, bounce);
  }

  // Inside a dielectric: absorption along the segment, and a free flight in a scattering medium.
  FlightEnd flyThroughMedium(const RayHit& h, int bounce) {
    const Material& inside = *scene_.materials[media_.top()];
    if (absorptionOf_ != media_.top()) {
      absorptionOf_ = media_.top();
      absorptionPerMm_ = inside.medium.absorptionPerMm(nm_);
    }
    const double segment = h.hit ? h.t : double(INFINITY);
    const lampyris::Flight flight = lampyris::flyThroughMedium(inside.medium, segment, rng_);
    if constexpr (SeesMediumSegments<Visitor>)
      if (inside.medium.scatters())
        visitor_.onMediumSegment(Vec3d(o_), dir_, flight.lengthMm, throughput_, media_.top(), bounce);
    if (std::isfinite(flight.lengthMm)) {
      const double kept = std::exp(-absorptionPerMm_ * flight.lengthMm);
      if constexpr (SeesAbsorption<Visitor>) visitor_.onAbsorbed(throughput_ * (1 - kept));
      bulkLost_ = throughput_ * (1 - kept);
      throughput_ *= kept;
    }
    if (!flight.scatters) return FlightEnd::ReachedSurface;
    if (haveLast_ && bulkLost_ > 0) lostAt(last_, bulkLost_);
    reportSegment(flight.lengthMm);
    origin_ = Vec3d(o_) + dir_ * flight.lengthMm;
    dir_ = scatterInMedium(dir_, inside.medium.g, rng_);
    o_ = Vec3f(origin_);
    fromSurface_ = false;
    visitor_.onMediumScatter(origin_, dir_, throughput_, media_.top());
    return FlightEnd::ScatteredInMedium;
  }

  // At the surface the flight reached: absorption, the BSDF's choice, roulette.
  bool scatterAt(const RayHit& h, int bounce) {
    last_ = makeSurfaceHit(scene_, embree_, h);
    haveLast_ = true;
    if (bulkLost_ > 0) lostAt(last_, bulkLost_);
    const Material& mat = *scene_.materials[last_.material];
    const Vec3d wo = -dir_;
    visitor_.onSurface(last_, wo, throughput_, bounce);
    if (mat.absorbs() || !scatterAtSurface(last_, mat, wo, nm_, TransportMode::Importance, rng_, scatter_)) {
      lostAt(last_, throughput_);
      visitor_.onEnd(PhotonEnd::Absorbed, throughput_);
      return false;
    }
    if constexpr (SeesBsdfSamples<Visitor>) visitor_.onBsdfSample(scatter_.flags);
    lostAt(last_, throughput_ * (1 - scatter_.weight));
    if constexpr (SeesAbsorption<Visitor>) visitor_.onAbsorbed(throughput_ * (1 - scatter_.weight));
    throughput_ *= scatter_.weight;
    crossInterface(media_, mat, last_, wo, scatter_.flags);
    if (const double survive = rouletteFactor(ws_, bounce, throughput_, rng_); survive != 1) {
      if (survive == 0) {
        visitor_.onEnd(PhotonEnd::Roulette, throughput_);
        return false;
      }
      throughput_ *= survive;
    }
    dir_ = normalize(scatter_.wi);
    fromSurface_ = true;
    return true;
  }

  void reportSegment(double lengthMm) {
    if constexpr (SeesSegments<Visitor>) visitor_.onSegment(Vec3d(o_), dir_, lengthMm, throughputAtStart_);
  }
  void lostAt(const SurfaceHit& where, double lost) {
    if constexpr (LocatesAbsorption<Visitor>)
      if (lost > 0) visitor_.onAbsorbedAt(where, lost);
  }

  const Scene& scene_;
  const EmbreeScene& embree_;
  Rng& rng_;
  const WalkSettings& ws_;
  Visitor& visitor_;
  Vec3d origin_, dir_;
  double nm_;
  Vec3f o_;
  double throughput_ = 1.0, throughputAtStart_ = 1.0;
  double bulkLost_ = 0;  // absorbed along this flight inside a dielectric
  MediumStack media_;
  // The absorption coefficient of the medium the photon is in, at its wavelength: looked up
  // when the photon enters another medium, not at every segment inside one.
  uint32_t absorptionOf_ = UINT32_MAX;
  double absorptionPerMm_ = 0;
  bool fromSurface_ = false;
  SurfaceHit last_;
  bool haveLast_ = false;  // `last_` is a surface this photon met
  SurfaceScatter scatter_;
};

}  // namespace walk_detail

template <PhotonVisitor Visitor>
void walkPhoton(const Scene& scene, const EmbreeScene& embree, Rng& rng, Vec3d origin, Vec3d dir, double nm,
                const WalkSettings& ws, Visitor& visitor) {
  walk_detail::PhotonWalk<Visitor>(scene, embree, rng, ws, visitor, origin, dir, nm).run();
}

}  // namespace lampyris
