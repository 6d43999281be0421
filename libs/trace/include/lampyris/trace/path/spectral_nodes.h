#pragma once
// Camera-path throughput per wavelength. A camera path is traced with one wavelength for its
// geometry, but the photons and shadow rays that reach its visibility points carry their own
// wavelengths, so each visibility point keeps its throughput at a few nodes and interpolates.
// The nodes span the scene's emission (Σ Φ·S(λ)·(x̄+ȳ+z̄)) with a density ∝ its square root, so a
// narrow LED line gets nodes a few nm apart. The geometry of a camera path ignores dispersion
// (one ior per path).
#include <algorithm>
#include <array>

#include "lampyris/scene/scene.h"

namespace lampyris {

constexpr int kSpectralNodes = 16;
using SpectralValues = std::array<float, kSpectralNodes>;
// A material's property at the nodes (an index, a reflectance, an absorption coefficient), looked
// up once per pass, in full precision: a vertex computes from it as from the spectrum itself.
using SpectralTable = std::array<double, kSpectralNodes>;

class SpectralNodes final {
 public:
  explicit SpectralNodes(const Scene& scene);
  [[nodiscard]] double nm(int k) const { return nm_[size_t(k)]; }
  // f(λk) at every node k.
  template <typename F>
  [[nodiscard]] SpectralTable tabulate(F&& f) const {
    SpectralTable t{};
    for (int k = 0; k < kSpectralNodes; ++k) t[size_t(k)] = f(nm_[size_t(k)]);
    return t;
  }
  // Monotone cubic (Fritsch–Butland tangents, as PCHIP) in λ between nodes, the end values held
  // outside them; `Values` is SpectralValues or anything indexable like it (PackedSpectrum).
  // It never overshoots its neighbours (so stays ≥ 0) and is exact where the throughput is
  // linear over the neighbouring nodes; on a steep colour filter it is 2–5× closer than linear.
  template <typename Values>
  [[nodiscard]] double interpolate(const Values& v, double l) const {
    if (l <= nm_.front()) return double(v[0]);
    if (l >= nm_.back()) return double(v[kSpectralNodes - 1]);
    const size_t k = size_t(std::upper_bound(nm_.begin(), nm_.end(), l) - nm_.begin()) - 1;
    const double h = nm_[k + 1] - nm_[k], y0 = double(v[k]), y1 = double(v[k + 1]);
    const double slope = (y1 - y0) / h;
    const double m0 =
        k == 0 ? slope : tangent(nm_[k] - nm_[k - 1], (y0 - double(v[k - 1])) / (nm_[k] - nm_[k - 1]), h, slope);
    const double m1 = k + 2 == size_t(kSpectralNodes) ? slope
                                                      : tangent(h, slope, nm_[k + 2] - nm_[k + 1],
                                                                (double(v[k + 2]) - y1) / (nm_[k + 2] - nm_[k + 1]));
    const double t = (l - nm_[k]) / h, t2 = t * t, t3 = t2 * t;
    return (2 * t3 - 3 * t2 + 1) * y0 + (t3 - 2 * t2 + t) * h * m0 + (-2 * t3 + 3 * t2) * y1 + (t3 - t2) * h * m1;
  }

 private:
  // The tangent at a node between intervals of widths ha, hb and slopes da, db: their weighted
  // harmonic mean, 0 at an extremum (Fritsch & Butland 1984).
  static double tangent(double ha, double da, double hb, double db) {
    if (!(da * db > 0)) return 0.0;
    return 3 * (ha + hb) / ((2 * hb + ha) / da + (hb + 2 * ha) / db);
  }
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
