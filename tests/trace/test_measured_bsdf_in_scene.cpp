// A measured BSDF table (the real Zemax file test_13_planesymmetric_brdf_zemax.bsdf) and the
// material fitted to it, each on a flat sample lit by a collimated beam and traced in a scene,
// against the same BSDF evaluated directly: the single-bounce far field of a sample receiving
// flux Φ from direction wo is I(ω) = Φ·f(wo, ω)·cos θω (E·A = Φ), averaged over each bin.
// The beam is a ray file (100 parallel rays on a 1 mm square, at 37°: between the table's
// incidences 35° and 40°, so its interpolation is traced too) aimed at a 6 mm square sample.
// Comparison: every bin where Φ·f·cos·ΔΩ is worth at least 50 photons per pass, z against the
// run's own noise within the family-wise threshold (1e-3, t with P − 1 dof); no light where the
// BSDF has none.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "far_field_exact.h"
#include "lampyris/bsdf/fit.h"
#include "lampyris/bsdf/measured.h"
#include "lampyris/core/statistics.h"
#include "lampyris/core/text.h"
#include "trace_harness.h"

namespace lampyris {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kThetaIDeg = 37, kFluxLm = 10;
constexpr long kPhotons = 100000, kPasses = 10;
const std::string kTable = std::string(LAMPYRIS_TEST_DATA_DIR) + "/real/bsdf/test_13_planesymmetric_brdf_zemax.bsdf";

// From the sample toward the beam's source (the BSDF's wo for photons).
Vec3d towardSource() {
  const double t = kThetaIDeg * kPi / 180;
  return {-std::sin(t), 0, std::cos(t)};
}

// 10 × 10 parallel rays (Zemax text columns x y z l m n flux) hitting [−0.5, 0.5]² of the
// plane z = 0 from 20 mm away.
std::string collimatedBeam() {
  const Vec3d dir = -towardSource();
  std::string s;
  char row[160];
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) {
      const Vec3d hit{-0.45 + 0.1 * i, -0.45 + 0.1 * j, 0}, start = hit - dir * 20.0;
      std::snprintf(row, sizeof row, "%.9f %.9f %.9f %.12f %.12f %.12f 1\n", start.x, start.y, start.z, dir.x, dir.y,
                    dir.z);
      s += row;
    }
  return s;
}

std::string sampleScene(const std::string& material, const std::string& beamFile) {
  return "version: 1\n"
         "geometry:\n  - {name: sample, shape: {type: rectangle, center: [0, 0, 0], normal: [0, 0, 1], up: [0, 1, 0], "
         "size: [6, 6]}, material: m}\n"
         "materials:\n  m: " +
         material +
         "\n"
         "sources:\n  - {name: beam, position: [0, 0, 0], axis: [0, 0, 1], up: [0, 1, 0], flux_lm: " +
         std::to_string(kFluxLm) +
         ",\n"
         "     distribution: {rayfile: " +
         beamFile +
         "}, spectrum: {peak_nm: 550, fwhm_nm: 20}}\n"
         "detectors:\n  intensity: {axis: [0, 0, 1], up: [0, 1, 0], right: [1, 0, 0], h_deg: [-80, 80, 10], v_deg: "
         "[-80, 80, 10]}\n";
}

// The traced far field of `material` against Φ·f(wo, ω)·cos θω from `bsdf` itself.
void expectSingleBounceFarField(const std::string& name, const std::string& material, const Bsdf& bsdf) {
  const auto dir = testing::testDir("measured_in_scene_" + name);
  const std::string beam = testing::writeText(dir / "beam.txt", collimatedBeam());
  const auto r = testing::traceScene(dir, sampleScene(material, beam), kPhotons, kPasses, 5);
  ASSERT_TRUE(r.scene.intensity.has_value());
  const IntensityGrid& g = r.grid;
  const Vec3d wo = towardSource();
  auto exactOf = [&](int ih, int iv) {
    return testing::binAverage(g, r.scene.intensity->frame, ih, iv, [&](const Vec3d& w) {
      return w.z > 0 ? kFluxLm * bsdf.eval(wo, w, 550, TransportMode::Importance) * w.z : 0.0;
    });
  };
  std::vector<double> exact(g.Y.size());
  int compared = 0;
  for (int iv = 0; iv < g.v.count(); ++iv)
    for (int ih = 0; ih < g.h.count(); ++ih) {
      exact[g.index(ih, iv)] = exactOf(ih, iv);
      compared += exact[g.index(ih, iv)] * g.binSolidAngle(ih, iv) / kFluxLm * kPhotons >= 50;
    }
  ASSERT_GT(compared, 100) << name;
  const double t = familyThreshold(compared, kPasses - 1);
  for (int iv = 0; iv < g.v.count(); ++iv)
    for (int ih = 0; ih < g.h.count(); ++ih) {
      const size_t i = g.index(ih, iv);
      if (exact[i] == 0) {
        EXPECT_EQ(g.Y[i], 0) << name << ": light at H " << g.h.at(ih) << " V " << g.v.at(iv)
                             << " where the BSDF has none";
        continue;
      }
      if (exact[i] * g.binSolidAngle(ih, iv) / kFluxLm * kPhotons < 50) continue;
      EXPECT_LE(std::abs(g.Y[i] - exact[i]), t * g.relNoise[i] * g.Y[i])
          << name << " H " << g.h.at(ih) << " V " << g.v.at(iv) << ": traced " << g.Y[i] << " cd ± "
          << 100 * g.relNoise[i] << " %, BSDF " << exact[i] << " cd";
    }
}

TEST(MeasuredBsdfInScene, ZemaxTableTracedEqualsItsEvaluation) {
  const auto bsdf = loadMeasuredBsdf(kTable);
  ASSERT_TRUE(bsdf.ok()) << bsdf.error().toString();
  expectSingleBounceFarField("zemax", "{type: measured, file: " + kTable + "}", **bsdf);
}

TEST(MeasuredBsdfInScene, MaterialFittedToTheZemaxTableTracedEqualsItsEvaluation) {
  const auto table = readMeasuredTable(kTable);
  ASSERT_TRUE(table.ok()) << table.error().toString();
  const auto fit = fitMeasuredTable(*table, FitModel::LambertAbg);
  ASSERT_TRUE(fit.ok()) << fit.error().toString();
  const auto dir = testing::testDir("measured_in_scene_fit");
  const std::string path = (dir / "zemax.fit.yaml").string();
  ASSERT_TRUE(writeFileAtomically(path, fitToYaml(*fit)).ok());
  const auto bsdf = loadFittedBsdf(path);
  ASSERT_TRUE(bsdf.ok()) << bsdf.error().toString();
  expectSingleBounceFarField("fitted", "{type: fitted, file: " + path + "}", **bsdf);
}

}  // namespace
}  // namespace lampyris
