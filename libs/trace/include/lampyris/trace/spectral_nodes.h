#pragma once
// Camera-path throughput per wavelength. A camera path is traced with one wavelength for its
// geometry, but the photons and shadow rays that reach its visibility points carry their own
// wavelengths, so each visibility point keeps its throughput at a few nodes and interpolates.
// The nodes are placed at equal quantiles of the scene's emission (Σ Φ·S(λ)·(x̄+ȳ+z̄)), so a
// narrow LED line gets nodes a few nm apart. Exact for throughputs linear between nodes; the
// geometry of a camera path ignores dispersion (one ior per path).
#include <algorithm>
#include <array>

#include "lampyris/scene/scene.h"

namespace lampyris {

constexpr int kSpectralNodes = 16;
using SpectralValues = std::array<float, kSpectralNodes>;

class SpectralNodes final {
 public:
  explicit SpectralNodes(const Scene& scene);
  [[nodiscard]] double nm(int k) const { return nm_[size_t(k)]; }
  // Linear in λ between nodes, the end values held outside them; `Values` is SpectralValues or
  // anything indexable like it (PackedSpectrum).
  template <typename Values>
  [[nodiscard]] double interpolate(const Values& v, double l) const {
    if (l <= nm_.front()) return double(v[0]);
    if (l >= nm_.back()) return double(v[kSpectralNodes - 1]);
    const size_t k = size_t(std::upper_bound(nm_.begin(), nm_.end(), l) - nm_.begin()) - 1;
    const double t = (l - nm_[k]) / (nm_[k + 1] - nm_[k]);
    return double(v[k]) * (1 - t) + double(v[k + 1]) * t;
  }

 private:
  std::array<double, kSpectralNodes> nm_{};
};

inline SpectralValues spectralOnes() {
  SpectralValues v;
  v.fill(1.0f);
  return v;
}
inline float spectralMax(const SpectralValues& v) {
  float m = 0;
  for (float x : v) m = x > m ? x : m;
  return m;
}

}  // namespace lampyris
