#pragma once
// For the stress tests: a scene written inline, loaded through the real loader, and single
// photons walked through it from a chosen origin and direction (walkPhoton, the forward
// tracer's own walk), with a visitor that records everything that happens to each photon.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "lampyris/trace/path/embree_scene.h"
#include "lampyris/trace/path/photon_walk.h"
#include "trace_harness.h"

namespace lampyris::testing {

// What happened to one photon: where its weight went, how many surfaces it met, and whether any
// number it reported was not finite.
struct PhotonRecord {
  double escaped = 0, absorbed = 0, limit = 0, leaked = 0;
  Vec3d escapeDir{0, 0, 0};
  long surfaces = 0;
  bool nonFinite = false;
  PhotonEnd end = PhotonEnd::Escaped;
  void onEscape(const Vec3d& dir, double w) {
    nonFinite |= !std::isfinite(w) || !isFinite(dir);
    escaped += w;
    escapeDir = dir;
  }
  void onSurface(const SurfaceHit& h, const Vec3d& wo, double w, int) {
    nonFinite |= !std::isfinite(w) || !isFinite(h.p) || !isFinite(h.ng) || !isFinite(wo);
    ++surfaces;
  }
  void onMediumScatter(const Vec3d&, const Vec3d&, double, uint32_t) {}
  void onAbsorbed(double lost) {
    nonFinite |= !std::isfinite(lost);
    absorbed += lost;
  }
  void onEnd(PhotonEnd why, double w) {
    nonFinite |= !std::isfinite(w);
    end = why;
    if (why == PhotonEnd::BounceLimit)
      limit += w;
    else if (why == PhotonEnd::Leaked)
      leaked += w;
    else if (why == PhotonEnd::Absorbed)
      absorbed += w;
  }
};

inline PhotonRecord walkOne(const LoadedScene& s, uint64_t index, const Vec3d& origin, const Vec3d& dir, int maxBounces,
                            double nm = 550) {
  Rng rng(77, 3, index);
  WalkSettings ws;
  ws.maxBounces = maxBounces;
  PhotonRecord r;
  walkPhoton(s.scene, *s.embree, rng, origin, normalize(dir), nm, ws, r);
  return r;
}

}  // namespace lampyris::testing
