#include "lampyris/trace/spectral_nodes.h"

#include <algorithm>
#include <vector>

#include "lampyris/core/cie.h"

namespace lampyris {

namespace {
// The outer nodes sit at these emission quantiles: outside them a throughput is held at the end
// node's value. At the quantiles (k + ½)/16 used before, 3 % of the light at each end was held,
// and a red lens's cut-on (transmittance falling by tens of % below the first node) gave the
// image 0.2 % more intensity at the beam's peak than the forward tracer.
constexpr double kTail = 1e-3;
}  // namespace

SpectralNodes::SpectralNodes(const Scene& scene) {
  // Emission weight on a 0.5 nm grid over the CIE range, normalised per source to its flux.
  const double step = 0.5;
  const int n = int((kCieMaxNm - kCieMinNm) / step);
  std::vector<double> cdf(size_t(n) + 1, 0.0);
  std::vector<double> weight(size_t(n), 0.0);
  for (const auto& s : scene.sources) {
    double y = 0;
    for (int i = 0; i < n; ++i) y += s.spectrum(kCieMinNm + (i + 0.5) * step) * photopicV(kCieMinNm + (i + 0.5) * step);
    if (!(y > 0)) continue;
    for (int i = 0; i < n; ++i) {
      const double l = kCieMinNm + (i + 0.5) * step;
      weight[size_t(i)] += s.fluxLm / y * s.spectrum(l) * cmf(l).sum();
    }
  }
  for (int i = 0; i < n; ++i) cdf[size_t(i) + 1] = cdf[size_t(i)] + weight[size_t(i)];
  const double total = cdf.back();
  for (int k = 0; k < kSpectralNodes; ++k) {
    if (!(total > 0)) { nm_[size_t(k)] = kCieMinNm + (k + 0.5) * (kCieMaxNm - kCieMinNm) / kSpectralNodes; continue; }
    const double target = (kTail + (1 - 2 * kTail) * k / (kSpectralNodes - 1)) * total;
    const auto it = std::lower_bound(cdf.begin(), cdf.end(), target);
    const int i = std::clamp(int(it - cdf.begin()) - 1, 0, n - 1);
    const double w = weight[size_t(i)] > 0 ? (target - cdf[size_t(i)]) / weight[size_t(i)] : 0.5;
    nm_[size_t(k)] = kCieMinNm + (i + std::clamp(w, 0.0, 1.0)) * step;
  }
  // Quantiles of a very narrow line may coincide: keep the nodes strictly increasing.
  for (int k = 1; k < kSpectralNodes; ++k) nm_[size_t(k)] = std::max(nm_[size_t(k)], nm_[size_t(k - 1)] + 1e-3);
}

}  // namespace lampyris
