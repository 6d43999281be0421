#pragma once
// Several walk visitors (photon_walk.h) as one: every call goes to each of them in order. An
// optional call exists only when one of them declares it, so the walk does for the fan-out
// exactly the work its visitors ask for, and no more.
#include <cstdint>
#include <tuple>

#include "lampyris/trace/path/photon_walk.h"

namespace lampyris {

template <typename... V>
class FanOutVisitor {
 public:
  explicit FanOutVisitor(V&... visitors) : v_(visitors...) {}
  void onEscape(const Vec3d& dir, double throughput) {
    each([&](auto& v) { v.onEscape(dir, throughput); });
  }
  void onSurface(const SurfaceHit& hit, const Vec3d& wo, double throughput, int bounce) {
    each([&](auto& v) { v.onSurface(hit, wo, throughput, bounce); });
  }
  void onMediumScatter(const Vec3d& at, const Vec3d& dir, double throughput, uint32_t medium) {
    each([&](auto& v) { v.onMediumScatter(at, dir, throughput, medium); });
  }
  void onEnd(PhotonEnd why, double throughput) {
    each([&](auto& v) { v.onEnd(why, throughput); });
  }
  void onSegment(const Vec3d& from, const Vec3d& dir, double lengthMm,
                 double throughput) requires(SeesSegments<V> || ...) {
    each([&]<typename X>(X& v) {
      if constexpr (SeesSegments<X>) v.onSegment(from, dir, lengthMm, throughput);
    });
  }
  void onMediumSegment(const Vec3d& from, const Vec3d& dir, double length, double throughput, uint32_t medium,
                       int bounce) requires(SeesMediumSegments<V> || ...) {
    each([&]<typename X>(X& v) {
      if constexpr (SeesMediumSegments<X>) v.onMediumSegment(from, dir, length, throughput, medium, bounce);
    });
  }
  void onBsdfSample(unsigned lobeFlags) requires(SeesBsdfSamples<V> || ...) {
    each([&]<typename X>(X& v) {
      if constexpr (SeesBsdfSamples<X>) v.onBsdfSample(lobeFlags);
    });
  }
  void onAbsorbed(double lost) requires(SeesAbsorption<V> || ...) {
    each([&]<typename X>(X& v) {
      if constexpr (SeesAbsorption<X>) v.onAbsorbed(lost);
    });
  }
  void onAbsorbedAt(const SurfaceHit& where, double lost) requires(LocatesAbsorption<V> || ...) {
    each([&]<typename X>(X& v) {
      if constexpr (LocatesAbsorption<X>) v.onAbsorbedAt(where, lost);
    });
  }

 private:
  template <typename F>
  void each(F&& f) {
    std::apply([&](auto&... v) { (f(v), ...); }, v_);
  }
  std::tuple<V&...> v_;
};

}  // namespace lampyris
