// Per-source far-field tallies recombined for other fluxes and colours
// against a re-trace and against the colour of the mixed spectrum. Seeds fixed; per-bin
// comparisons use the family-wise false-alarm probability 1e-3 over the bins compared
// (Bonferroni on t with passes − 1 dof), the chromaticity ones z = 3.29 (two-sided 1e-3).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "lampyris/core/cie.h"
#include "lampyris/core/statistics.h"
#include "lampyris/trace/far_field/source_far_field.h"
#include "trace_harness.h"

namespace lampyris {

using testing::loadInline;
using testing::testDir;
using testing::traceScene;

namespace {

constexpr long kPhotons = 100000, kPasses = 12;
constexpr uint64_t kSeed = 7;

// Two Lambertian LEDs, the second 5 mm beside the first and tilted 40° toward +x, so the two
// sources light the grid differently; `b` may share a's position and axis instead.
std::string twoLeds(double fluxA, double fluxB, bool colocated) {
  const std::string posB = colocated ? "[0, 0, 0]" : "[5, 0, 0]";
  const std::string axisB = colocated ? "[0, 0, 1]" : "[0.642788, 0, 0.766044]";
  return R"(version: 1
sources:
  - {name: a, type: led, position: [0, 0, 0], axis: [0, 0, 1], up: [0, 1, 0], emitter_mm: [0.5, 0.5],
     flux_lm: )" +
         std::to_string(fluxA) + R"(, distribution: lambertian, spectrum: {peak_nm: 590, fwhm_nm: 20}}
  - {name: b, type: led, position: )" +
         posB + ", axis: " + axisB + R"(, up: [0, 1, 0], emitter_mm: [0.5, 0.5],
     flux_lm: )" +
         std::to_string(fluxB) + R"(, distribution: lambertian, spectrum: {peak_nm: 630, fwhm_nm: 20}}
detectors:
  intensity: {axis: [0, 0, 1], up: [0, 1, 0], h_deg: [-85, 85, 10], v_deg: [-85, 85, 10]}
)";
}

struct PerSourceRun {
  testing::LoadedScene loaded;
  std::unique_ptr<SourceFarFieldAccumulator> acc;
};

PerSourceRun tracePerSource(const std::string& dir, const std::string& yaml) {
  PerSourceRun r{loadInline(testDir(dir), yaml), nullptr};
  FarFieldAccumulator binning(*r.loaded.scene.intensity);
  ForwardTracer tracer(r.loaded.scene, *r.loaded.embree, binning);
  r.acc = std::make_unique<SourceFarFieldAccumulator>(*r.loaded.scene.intensity, r.loaded.scene.sources.size());
  DriverOptions d;
  d.limits.minPasses = d.limits.maxPasses = kPasses;
  d.limits.targetNoise = 1e-9;
  d.limits.maxSeconds = 1e9;
  runSourceFarField(tracer, *r.acc, kSeed, kPhotons, d);
  return r;
}

// x, y of all the light in the grid.
std::pair<double, double> gridChromaticity(const IntensityGrid& g) {
  XYZ t;
  for (int iv = 0; iv < g.v.count(); ++iv)
    for (int ih = 0; ih < g.h.count(); ++ih) {
      const size_t i = g.index(ih, iv);
      t += XYZ{g.X[i], g.Y[i], g.Z[i]} * g.binSolidAngle(ih, iv);
    }
  const double s = t.X + t.Y + t.Z;
  return {t.X / s, t.Y / s};
}

}  // namespace

// With nominal fluxes the per-source run is the single-tally run of the same photons: the same
// values, and the same noise (which needs the between-source covariances of each pass).
TEST(SourceFarField, NominalCombinationIsTheSingleTallyRun) {
  const std::string yaml = twoLeds(10, 10, false);
  const PerSourceRun per = tracePerSource("source_ff_nominal", yaml);
  const auto single = traceScene(testDir("source_ff_nominal_single"), yaml, kPhotons, kPasses, kSeed);
  const IntensityGrid n = per.acc->nominal();
  ASSERT_EQ(n.Y.size(), single.grid.Y.size());
  for (size_t i = 0; i < n.Y.size(); ++i) {
    EXPECT_NEAR(n.Y[i], single.grid.Y[i], 1e-9 * (1 + single.grid.Y[i])) << "bin " << i;
    EXPECT_NEAR(n.X[i], single.grid.X[i], 1e-9 * (1 + single.grid.X[i])) << "bin " << i;
    if (std::isfinite(single.grid.relNoise[i])) {
      EXPECT_NEAR(n.relNoise[i], single.grid.relNoise[i], 1e-6 * single.grid.relNoise[i]) << "bin " << i;
    }
  }
  EXPECT_NEAR(n.chromaticitySigma, single.grid.chromaticitySigma, 1e-6 * single.grid.chromaticitySigma);
}

// Fluxes 4 and 16 lm recombined from a run at 10 and 10 lm equal a re-trace at 4 and 16 lm
// (other seed) in every lit bin, within the two runs' joint noise.
TEST(SourceFarField, RecombinedFluxesMatchAReTrace) {
  const PerSourceRun per = tracePerSource("source_ff_flux", twoLeds(10, 10, false));
  const IntensityGrid got = per.acc->combine({{0.4, 0.4, 0.4}, {1.6, 1.6, 1.6}});
  const auto direct = traceScene(testDir("source_ff_flux_direct"), twoLeds(4, 16, false), kPhotons, kPasses, 99);
  const IntensityGrid& want = direct.grid;
  int compared = 0;
  std::vector<double> noiseRatio;
  for (size_t i = 0; i < got.Y.size(); ++i)
    if (got.Y[i] > 0 && want.Y[i] > 0 && std::isfinite(want.relNoise[i])) ++compared;
  ASSERT_GT(compared, 100);
  const double t = familyThreshold(compared, kPasses - 1);
  for (size_t i = 0; i < got.Y.size(); ++i) {
    if (!(got.Y[i] > 0 && want.Y[i] > 0 && std::isfinite(want.relNoise[i]))) continue;
    const double sa = got.relNoise[i] * got.Y[i], sb = want.relNoise[i] * want.Y[i];
    EXPECT_LE(std::abs(got.Y[i] - want.Y[i]), t * std::hypot(sa, sb))
        << "bin " << i << ": recombined " << got.Y[i] << " cd, re-traced " << want.Y[i] << " cd";
    noiseRatio.push_back(got.relNoise[i] / want.relNoise[i]);
  }
  // The recombination's noise is of the photons it had (half per source, where the re-trace
  // gave 20 % and 80 %): the same order as the re-trace's, not zero and not inflated.
  std::nth_element(noiseRatio.begin(), noiseRatio.begin() + long(noiseRatio.size() / 2), noiseRatio.end());
  const double median = noiseRatio[noiseRatio.size() / 2];
  EXPECT_GT(median, 0.5);
  EXPECT_LT(median, 2.0);
}

// Two co-located LEDs of 590 and 630 nm at 3 and 17 lm recombined from 10 and 10 lm: the grid's
// colour is that of the mixed spectrum (CIE 1931 of 0.3·S_a/Y_a + 1.7·S_b/Y_b), and equals a
// re-trace at 3 and 17 lm.
TEST(SourceFarField, RecombinedColourIsThatOfTheMixedSpectrum) {
  const PerSourceRun per = tracePerSource("source_ff_colour", twoLeds(10, 10, true));
  const IntensityGrid got = per.acc->combine({{0.3, 0.3, 0.3}, {1.7, 1.7, 1.7}});
  const auto& sources = per.loaded.scene.sources;
  const XYZ a = spectrumToXYZ(sources[0].spectrum), b = spectrumToXYZ(sources[1].spectrum);
  const XYZ mixed = a * (3 / a.Y) + b * (17 / b.Y);
  const double s = mixed.X + mixed.Y + mixed.Z;
  const auto [x, y] = gridChromaticity(got);
  ASSERT_TRUE(std::isfinite(got.chromaticitySigma) && got.chromaticitySigma > 0);
  EXPECT_LE(std::abs(x - mixed.X / s), 3.29 * got.chromaticitySigma) << "x " << x << ", mixed " << mixed.X / s;
  EXPECT_LE(std::abs(y - mixed.Y / s), 3.29 * got.chromaticitySigma) << "y " << y << ", mixed " << mixed.Y / s;
  // The two tallies are far apart in colour, so the test sees the mixing: 590 nm is amber.
  EXPECT_GT(std::abs(a.X / (a.X + a.Y + a.Z) - b.X / (b.X + b.Y + b.Z)), 50 * got.chromaticitySigma);

  const auto direct = traceScene(testDir("source_ff_colour_direct"), twoLeds(3, 17, true), kPhotons, kPasses, 99);
  const auto [xd, yd] = gridChromaticity(direct.grid);
  const double joint = std::hypot(got.chromaticitySigma, direct.grid.chromaticitySigma);
  EXPECT_LE(std::abs(x - xd), 3.29 * joint);
  EXPECT_LE(std::abs(y - yd), 3.29 * joint);
}

// A chromaticity scale moves the colour of light through neutral optics (here none) exactly to
// the point asked for, and keeps the intensity.
TEST(SourceFarField, ChromaticityScaleMovesTheColourExactly) {
  const PerSourceRun per = tracePerSource("source_ff_chroma", twoLeds(10, 10, true));
  const IntensityGrid nominal = per.acc->combine({{1, 1, 1}, {0, 0, 0}});
  const auto [x0, y0] = gridChromaticity(nominal);
  const SourceScale moved = chromaticityScale(x0, y0, 0.60, 0.39);
  const IntensityGrid g = per.acc->combine({moved, {0, 0, 0}});
  const auto [x, y] = gridChromaticity(g);
  EXPECT_NEAR(x, 0.60, 1e-12);
  EXPECT_NEAR(y, 0.39, 1e-12);
  for (size_t i = 0; i < g.Y.size(); ++i) EXPECT_DOUBLE_EQ(g.Y[i], nominal.Y[i]);
}

}  // namespace lampyris
