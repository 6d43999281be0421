#include "lampyris/trace/path/spectral_nodes.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "lampyris/core/cie.h"

namespace lampyris {

namespace {
constexpr double kStepNm = 0.5;
const int kCells = int((kCieMaxNm - kCieMinNm) / kStepNm);

// The outer nodes sit at these emission quantiles: outside them a throughput is held at the end
// node's value. At the quantiles (k + ½)/16 used before, 3 % of the light at each end was held,
// and a red lens's cut-on (transmittance falling by tens of % below the first node) gave the
// image 0.2 % more intensity at the beam's peak than the forward tracer.
constexpr double kTail = 1e-3;
// Between them the node density goes as the square root of the emission: the tails, where a
// colour filter's edge often is, get nodes too. With density ∝ emission, a 6500 K source behind
// 9 mm of red PMMA passed 2.6 % too little light through the interpolation; with √ at most
// 0.24 % over red and amber LEDs and 2500–6500 K behind 1–9 mm (the cube root: 0.38 %).
constexpr double kDensityPower = 0.5;

// λ where the cumulative sum `cdf` of per-cell weights `w` (on the 0.5 nm grid) reaches `target`.
double quantileNm(const std::vector<double>& cdf, const std::vector<double>& w, double target) {
  const auto it = std::lower_bound(cdf.begin(), cdf.end(), target);
  const int i = std::clamp(int(it - cdf.begin()) - 1, 0, kCells - 1);
  const double f = w[size_t(i)] > 0 ? (target - cdf[size_t(i)]) / w[size_t(i)] : 0.5;
  return kCieMinNm + (i + std::clamp(f, 0.0, 1.0)) * kStepNm;
}

std::vector<double> cumulative(const std::vector<double>& w) {
  std::vector<double> cdf(w.size() + 1, 0.0);
  for (size_t i = 0; i < w.size(); ++i) cdf[i + 1] = cdf[i] + w[i];
  return cdf;
}
}  // namespace

SpectralNodes::SpectralNodes(const Scene& scene) {
  // Emission weight on the 0.5 nm grid over the CIE range, normalised per source to its flux.
  std::vector<double> weight(size_t(kCells), 0.0);
  auto at = [](int i) { return kCieMinNm + (i + 0.5) * kStepNm; };
  for (const auto& s : scene.sources) {
    double y = 0;
    for (int i = 0; i < kCells; ++i) y += s.spectrum(at(i)) * photopicV(at(i));
    if (!(y > 0)) continue;
    for (int i = 0; i < kCells; ++i) weight[size_t(i)] += s.fluxLm / y * s.spectrum(at(i)) * cmf(at(i)).sum();
  }
  const std::vector<double> cdf = cumulative(weight);
  if (!(cdf.back() > 0)) {
    for (int k = 0; k < kSpectralNodes; ++k)
      nm_[size_t(k)] = kCieMinNm + (k + 0.5) * (kCieMaxNm - kCieMinNm) / kSpectralNodes;
    return;
  }
  const double lo = quantileNm(cdf, weight, kTail * cdf.back()), hi = quantileNm(cdf, weight, (1 - kTail) * cdf.back());
  std::vector<double> density(size_t(kCells), 0.0);
  for (int i = 0; i < kCells; ++i)
    if (at(i) >= lo && at(i) <= hi) density[size_t(i)] = std::pow(weight[size_t(i)], kDensityPower);
  const std::vector<double> spread = cumulative(density);
  for (int k = 1; k + 1 < kSpectralNodes; ++k)
    nm_[size_t(k)] = quantileNm(spread, density, spread.back() * k / (kSpectralNodes - 1));
  nm_[0] = lo;
  nm_[size_t(kSpectralNodes - 1)] = hi;
  // Quantiles of a very narrow line may coincide: keep the nodes strictly increasing.
  for (int k = 1; k < kSpectralNodes; ++k) nm_[size_t(k)] = std::max(nm_[size_t(k)], nm_[size_t(k - 1)] + 1e-3);
}

}  // namespace lampyris
