// The camera path's throughput is kept at 16 wavelength nodes and interpolated between them:
// how much does that change what a steep colour filter passes? Against the exact luminous
// transmittance ∫ S ȳ T dλ / ∫ S ȳ dλ (midpoint rule, 0.05 nm) of the red PMMA lens of the
// samples (logistic cut-on at 600 nm, 3 mm), the node-interpolated T gives the same within the
// bounds below, for red LEDs and for white light (the filter's edge then lies in the emission's
// tail), through 3 mm and 9 mm of it. History: linear interpolation with T held over the outer
// 3 % of the emission gave +0.26 % for the red LED (the bias the orthographic image showed
// against the forward tracer at the red cup's peak, z = 3.7 with 4.8·10⁷ photons); nodes spaced
// ∝ the emission gave −2.6 % for 6500 K behind 9 mm.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "lampyris/core/cie.h"
#include "lampyris/scene/scene.h"
#include "lampyris/trace/path/spectral_nodes.h"

namespace lampyris {

namespace {

// Relative error of the node-interpolated luminous transmittance of `filter`^(mm/3) for `source`.
double interpolationError(const Spectrum& source, const Spectrum& filter, double mm) {
  Scene scene;
  Source s;
  s.spectrum = source;
  s.fluxLm = 1;
  scene.sources.push_back(s);
  const SpectralNodes nodes(scene);
  auto T = [&](double l) { return std::pow(filter(l), mm / 3); };
  SpectralValues atNodes;
  for (int k = 0; k < kSpectralNodes; ++k) atNodes[size_t(k)] = float(T(nodes.nm(k)));
  double exact = 0, interpolated = 0;
  for (double l = kCieMinNm + 0.025; l < kCieMaxNm; l += 0.05) {
    const double w = source(l) * photopicV(l);
    exact += w * T(l);
    interpolated += w * nodes.interpolate(atNodes, l);
  }
  return interpolated / exact - 1;
}

Spectrum redLens() {
  auto t =
      readSpectrumFile(std::string(LAMPYRIS_SOURCE_DIR) + "/data/materials/red_pmma_3mm.csv", Spectrum::Outside::Clamp);
  EXPECT_TRUE(t.ok()) << t.error().toString();
  return t.ok() ? *t : Spectrum::constant(1);
}

}  // namespace

TEST(SpectralNodes, RedLensTransmittanceThroughTheNodesEqualsTheExactIntegral) {
  const Spectrum lens = redLens();
  double worstLed = 0, worstWhite = 0;
  for (const double mm : {3.0, 9.0}) {
    for (const double peak : {615.0, 625.0, 635.0}) {
      const double e = interpolationError(Spectrum::gaussian(peak, 18), lens, mm);
      std::printf("red LED %.0f nm, %.0f mm: %+.3f %%\n", peak, mm, 100 * e);
      worstLed = std::max(worstLed, std::abs(e));
    }
    for (const double kelvin : {3000.0, 5000.0, 6500.0}) {
      const double e = interpolationError(Spectrum::blackbody(kelvin), lens, mm);
      std::printf("%.0f K, %.0f mm: %+.3f %%\n", kelvin, mm, 100 * e);
      worstWhite = std::max(worstWhite, std::abs(e));
    }
  }
  EXPECT_LT(worstLed, 1.5e-3);
  EXPECT_LT(worstWhite, 3e-3);
}

// The interpolation never leaves the range of the two nodes around λ (so a throughput stays
// ≥ 0 and a filter never passes more than its neighbours), and is exact on a straight line.
TEST(SpectralNodes, InterpolationStaysBetweenNeighboursAndIsExactOnALine) {
  Scene scene;
  Source s;
  s.spectrum = Spectrum::blackbody(4000);
  s.fluxLm = 1;
  scene.sources.push_back(s);
  const SpectralNodes nodes(scene);
  SpectralValues line, wild;
  uint32_t state = 12345;
  for (int k = 0; k < kSpectralNodes; ++k) {
    line[size_t(k)] = float(0.5 + 0.001 * (nodes.nm(k) - 550));
    state = state * 1664525u + 1013904223u;
    wild[size_t(k)] = float(state >> 8) / float(1 << 24) * (k % 3 == 0 ? 1.0f : 0.01f);  // jagged, with zeros nearly
  }
  for (double l = nodes.nm(0); l <= nodes.nm(kSpectralNodes - 1); l += 0.01) {
    EXPECT_NEAR(nodes.interpolate(line, l), 0.5 + 0.001 * (l - 550), 2e-7) << l;
    int k = 0;
    while (k + 2 < kSpectralNodes && nodes.nm(k + 1) <= l) ++k;
    const double lo = std::min(wild[size_t(k)], wild[size_t(k + 1)]),
                 hi = std::max(wild[size_t(k)], wild[size_t(k + 1)]);
    const double v = nodes.interpolate(wild, l);
    ASSERT_GE(v, lo - 1e-7) << l;
    ASSERT_LE(v, hi + 1e-7) << l;
  }
}

}  // namespace lampyris
