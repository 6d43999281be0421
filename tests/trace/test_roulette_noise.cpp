// Russian roulette at low reflectance keeps the reported noise honest.
//
// A collimated beam between two parallel mirrors of reflectance ρ = 0.05 leaves them after
// exactly six reflections, all in one far-field bin: I = Φ ρ⁶ / ΔΩ, and every bit of its noise
// is roulette's (a path falls to ρ⁴ = 6e-6 of its start before it leaves). 30 seeds of
// 4 passes of 20 000 photons: the spread of the bin over the seeds against the reported σ (the
// mean of σ² over the seeds), and the mean over seeds against I.
//   - The seeds' sample variance over the true variance is χ²₂₉/29: inside [0.45, 1.85] with
//     99.9 % probability (the mean reported σ² is itself an average of 30, a few per cent off).
//   - The mean of 30 independent runs lies within 3.5 of its standard errors of I (99.95 %).
// Without roulette's survival floor a path at ρ⁴ survived once in 40 000 at 40 000 times its
// weight: these runs held almost no survivor, so the bin read 0 or a single photon's weight.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "lampyris/core/statistics.h"
#include "trace_harness.h"

namespace lampyris {

using testing::testDir;
using testing::traceScene;
using testing::writeText;

namespace {

constexpr double kRho = 0.05, kFluxLm = 100;

// 10 × 10 parallel rays (Zemax text: x y z l m n flux) at 45° in the x-z plane, starting midway
// between the mirrors at x in [1, 3] mm: they reflect at x0 + 5, 15, …, 55 mm (six times) and
// leave past x = 60 mm, the mirrors' end.
std::string beam() {
  std::string s;
  char row[160];
  const double c = std::sqrt(0.5);
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) {
      std::snprintf(row, sizeof row, "%.6f %.6f 5 %.12f 0 %.12f 1\n", 1 + 0.2 * i, -2 + 0.4 * j, c, c);
      s += row;
    }
  return s;
}

std::string mirrorsScene(const std::string& beamFile) {
  char rho[32];
  std::snprintf(rho, sizeof rho, "%.2f", kRho);
  return std::string("version: 1\n") + "materials:\n  dim: {type: mirror, reflectance: " + rho +
         "}\n"
         "geometry:\n"
         "  - {name: lower, shape: {type: rectangle, center: [30, 0, 0], normal: [0, 0, 1], up: [0, 1, 0], size: [60, "
         "20]}, material: dim}\n"
         "  - {name: upper, shape: {type: rectangle, center: [30, 0, 10], normal: [0, 0, -1], up: [0, 1, 0], size: "
         "[60, 20]}, material: dim}\n"
         "sources:\n  - {name: beam, position: [0, 0, 0], axis: [0, 0, 1], up: [0, 1, 0], flux_lm: " +
         std::to_string(kFluxLm) + ", distribution: {rayfile: " + beamFile +
         "}, spectrum: {peak_nm: 550, fwhm_nm: 20}}\n"
         "detectors:\n  intensity: {axis: [0, 0, 1], up: [0, 1, 0], right: [1, 0, 0], h_deg: [-80, 80, 5], v_deg: "
         "[-20, 20, 5]}\n";
}

}  // namespace

TEST(RouletteNoise, ReportedSigmaMatchesTheSpreadOverSeedsAtReflectanceFivePercent) {
  const auto dir = testDir("roulette_noise");
  const std::string scene = mirrorsScene(writeText(dir / "beam.txt", beam()));
  constexpr int kSeeds = 30;
  std::vector<double> values;
  double reportedVar = 0, exact = 0;
  for (int seed = 0; seed < kSeeds; ++seed) {
    const auto r = traceScene(dir, scene, 20000, 4, uint64_t(400 + seed));
    const IntensityGrid& g = r.grid;
    const int ih = g.h.binOf(45), iv = g.v.binOf(0);
    const size_t i = g.index(ih, iv);
    exact = kFluxLm * std::pow(kRho, 6) / g.binSolidAngle(ih, iv);
    values.push_back(g.Y[i]);
    ASSERT_TRUE(std::isfinite(g.relNoise[i])) << "seed " << seed << ": no light in the bin, " << g.Y[i] << " cd";
    reportedVar += std::pow(g.relNoise[i] * g.Y[i], 2) / kSeeds;
  }
  double mean = 0;
  for (double v : values) mean += v / kSeeds;
  const double ratio = sampleVariance(values) / reportedVar;
  std::printf(
      "I exact %.6g cd, mean over seeds %.6g cd; spread %.4g cd, reported sigma %.4g cd (variance ratio %.3f)\n", exact,
      mean, std::sqrt(sampleVariance(values)), std::sqrt(reportedVar), ratio);
  EXPECT_GT(ratio, 0.45);
  EXPECT_LT(ratio, 1.85);
  EXPECT_LE(std::abs(mean - exact), 3.5 * std::sqrt(sampleVariance(values) / kSeeds));
}

}  // namespace lampyris
