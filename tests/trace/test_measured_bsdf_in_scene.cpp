// Measured BSDF tables traced in a scene: a flat sample lit by a collimated beam, its
// single-bounce far field I(ω) = Φ·f(wo, ω)·cos θω (E·A = Φ) averaged over each bin, against an
// answer the table did not produce:
// - closed-form tables (tests/data/closed_form_bsdf, written by make_tables.py from
//   f = ρ/π + A/(B + |β − β0|^g) without the project's code) in the Zemax, CSV and Klems
//   formats, against that formula (Klems: its mean over each basis patch, the most a
//   piecewise-constant basis can hold), so an angle, azimuth or cosine convention error of a
//   reader fails;
// - the real Zemax file test_13_planesymmetric_brdf_zemax.bsdf and the material fitted to it
//   against their own evaluation (the trace, sampling and interpolation between the table's
//   incidences, not the reader).
// The beam is a ray file (100 parallel rays on a 1 mm square) aimed at a 6 mm square sample.
// Comparison: every bin where Φ·f·cos·ΔΩ is worth at least 500 of the run's 10⁶ photons, z
// against the run's own noise within the family-wise threshold (α = 1e-3 over the bins compared,
// t with P − 1 dof: a correct table fails with probability ≤ 0.1 %); no light where the BSDF has
// none. Seed fixed (5). Each test traces 10⁶ photons: 1.5 to 3.5 s in Release on a shared 2-core
// machine.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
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
constexpr double kFluxLm = 10;
// A run's photons: per pass and passes (the dof of its noise estimate are passes − 1).
struct Budget {
  long photons = 100000, passes = 10;
};
const std::string kTable = std::string(LAMPYRIS_TEST_DATA_DIR) + "/real/bsdf/test_13_planesymmetric_brdf_zemax.bsdf";

// From the sample toward the beam's source (the BSDF's wo for photons), θ from the normal.
Vec3d towardSource(double thetaDeg) {
  const double t = thetaDeg * kPi / 180;
  return {-std::sin(t), 0, std::cos(t)};
}

// 10 × 10 parallel rays (Zemax text columns x y z l m n flux) hitting [−0.5, 0.5]² of the
// plane z = 0 from 20 mm away.
std::string collimatedBeam(double thetaDeg) {
  const Vec3d dir = -towardSource(thetaDeg);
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

// A bin is compared when its expected flux is worth at least 500 of the run's 10⁶ photons.
bool worthComparing(double expectedFluxLm) { return expectedFluxLm / kFluxLm * 1e6 >= 500; }

// f(wo, ω) in the sample's frame (z its normal), the answer a trace is held to.
using BsdfFn = std::function<double(const Vec3d& wo, const Vec3d& w)>;

// The traced far field of `material` lit at thetaIDeg against Φ·f(wo, ω)·cos θω, bin by bin.
void expectSingleBounceFarField(const std::string& name, const std::string& material, double thetaIDeg, const BsdfFn& f,
                                int quadrature = 24, Budget budget = {}) {
  const auto dir = testing::testDir("measured_in_scene_" + name);
  const std::string beam = testing::writeText(dir / "beam.txt", collimatedBeam(thetaIDeg));
  const auto r = testing::traceScene(dir, sampleScene(material, beam), budget.photons, budget.passes, 5);
  ASSERT_TRUE(r.scene.intensity.has_value());
  const IntensityGrid& g = r.grid;
  const Vec3d wo = towardSource(thetaIDeg);
  auto exactOf = [&](int ih, int iv) {
    return testing::binAverage(
        g, r.scene.intensity->frame, ih, iv, [&](const Vec3d& w) { return w.z > 0 ? kFluxLm * f(wo, w) * w.z : 0.0; },
        quadrature);
  };
  std::vector<double> exact(g.Y.size());
  int compared = 0;
  for (int iv = 0; iv < g.v.count(); ++iv)
    for (int ih = 0; ih < g.h.count(); ++ih) {
      exact[g.index(ih, iv)] = exactOf(ih, iv);
      compared += worthComparing(exact[g.index(ih, iv)] * g.binSolidAngle(ih, iv));
    }
  ASSERT_GT(compared, 100) << name;
  const double t = familyThreshold(compared, double(budget.passes - 1));
  double worstZ = 0, traced = 0, expected = 0;
  for (int iv = 0; iv < g.v.count(); ++iv)
    for (int ih = 0; ih < g.h.count(); ++ih) {
      const size_t i = g.index(ih, iv);
      if (exact[i] == 0) {
        EXPECT_EQ(g.Y[i], 0) << name << ": light at H " << g.h.at(ih) << " V " << g.v.at(iv)
                             << " where the BSDF has none";
        continue;
      }
      if (!worthComparing(exact[i] * g.binSolidAngle(ih, iv))) continue;
      worstZ = std::max(worstZ, std::abs(g.Y[i] - exact[i]) / (g.relNoise[i] * g.Y[i]));
      traced += g.Y[i] * g.binSolidAngle(ih, iv);
      expected += exact[i] * g.binSolidAngle(ih, iv);
      EXPECT_LE(std::abs(g.Y[i] - exact[i]), t * g.relNoise[i] * g.Y[i])
          << name << " H " << g.h.at(ih) << " V " << g.v.at(iv) << ": traced " << g.Y[i] << " cd ± "
          << 100 * g.relNoise[i] << " %, expected " << exact[i] << " cd";
    }
  std::printf("%s: %d bins, worst |z| %.2f (threshold %.2f), traced / expected flux in them %.4f\n", name.c_str(),
              compared, worstZ, t, traced / expected);
}

void expectTracedEqualsItsEvaluation(const std::string& name, const std::string& material, const Bsdf& bsdf) {
  // 37°: between the real table's incidences 35° and 40°, so its interpolation is traced too.
  expectSingleBounceFarField(name, material, 37, [&](const Vec3d& wo, const Vec3d& w) {
    return bsdf.eval(wo, w, 550, TransportMode::Importance);
  });
}

// The formula make_tables.py wrote (its RHO, A, B, G), evaluated here, not by the project.
constexpr double kRho = 0.3, kA = 0.05, kB = 0.15, kG = 2;
double closedForm(const Vec3d& wo, const Vec3d& wi) {
  const double d = std::hypot(wi.x + wo.x, wi.y + wo.y);
  return kRho / kPi + kA / (kB + std::pow(d, kG));
}

// The same 10⁶ photons in 40 passes: 39 dof make the noise estimate firm enough for a family-wise
// threshold near 5σ (10 passes give 9.6σ), so a bias of a few percent in a bright bin fails.
const Budget kClosedFormBudget{25000, 40};
const std::string kClosedForm = std::string(LAMPYRIS_TEST_DATA_DIR) + "/closed_form_bsdf/";

// The Klems Full basis (LBNL/WINDOW): rings of θ bounds, patch j of a ring centred on
// φ = j·360°/n.
struct KlemsRingDef {
  double lo, hi;
  int n;
};
constexpr KlemsRingDef kKlemsFull[] = {{0, 5, 1},    {5, 15, 8},   {15, 25, 16}, {25, 35, 20}, {35, 45, 24},
                                       {45, 55, 24}, {55, 65, 24}, {65, 75, 16}, {75, 90, 12}};

// Ring and patch of an upper-hemisphere direction.
std::pair<int, int> klemsPatchOf(const Vec3d& w) {
  const double theta = std::acos(std::clamp(w.z, -1.0, 1.0)) * 180 / kPi;
  int k = 0;
  while (k < 8 && theta >= kKlemsFull[k].hi) ++k;
  const double dphi = 360.0 / kKlemsFull[k].n;
  double phi = std::atan2(w.y, w.x) * 180 / kPi;
  if (phi < 0) phi += 360;
  return {k, int(std::floor(phi / dphi + 0.5)) % kKlemsFull[k].n};
}

// Mean of the formula over patch (k, j) per projected solid angle (uniform in sin²θ and φ).
double klemsPatchMean(const Vec3d& wo, int k, int j) {
  constexpr int n = 32;
  const double s0 = std::pow(std::sin(kKlemsFull[k].lo * kPi / 180), 2);
  const double s1 = std::pow(std::sin(kKlemsFull[k].hi * kPi / 180), 2);
  const double dphi = 2 * kPi / kKlemsFull[k].n;
  double sum = 0;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      const double r = std::sqrt(s0 + (s1 - s0) * (a + 0.5) / n), phi = (j - 0.5 + (b + 0.5) / n) * dphi;
      sum += closedForm(wo, {r * std::cos(phi), r * std::sin(phi), std::sqrt(1 - r * r)});
    }
  return sum / (n * n);
}

TEST(MeasuredBsdfInScene, ZemaxTableTracedEqualsItsEvaluation) {
  const auto bsdf = loadMeasuredBsdf(kTable);
  ASSERT_TRUE(bsdf.ok()) << bsdf.error().toString();
  expectTracedEqualsItsEvaluation("zemax", "{type: measured, file: " + kTable + "}", **bsdf);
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
  expectTracedEqualsItsEvaluation("fitted", "{type: fitted, file: " + path + "}", **bsdf);
}

// 40°: an incidence of both tables, so no blend between incidences stands between the table and
// the formula.
TEST(MeasuredBsdfInScene, ClosedFormZemaxTableTracesTheFormula) {
  expectSingleBounceFarField("closed_form_zemax", "{type: measured, file: " + kClosedForm + "lambert_abg.bsdf}", 40,
                             closedForm, 24, kClosedFormBudget);
}

TEST(MeasuredBsdfInScene, ClosedFormCsvTableTracesTheFormula) {
  expectSingleBounceFarField("closed_form_csv", "{type: measured, file: " + kClosedForm + "lambert_abg.csv}", 40,
                             closedForm, 24, kClosedFormBudget);
}

// The beam travels along the centre of Klems patch (40°, φ 0): the matrix column of that patch
// holds the formula's patch means for exactly this incidence. Bins straddle patch edges, hence
// the finer quadrature of the bin mean.
TEST(MeasuredBsdfInScene, ClosedFormKlemsTableTracesItsPatchMeans) {
  const Vec3d wo = towardSource(40);
  std::vector<std::vector<double>> means(9);
  for (int k = 0; k < 9; ++k)
    for (int j = 0; j < kKlemsFull[k].n; ++j) means[size_t(k)].push_back(klemsPatchMean(wo, k, j));
  expectSingleBounceFarField(
      "closed_form_klems", "{type: measured, file: " + kClosedForm + "lambert_abg_klems.xml}", 40,
      [&](const Vec3d&, const Vec3d& w) {
        const auto [k, j] = klemsPatchOf(w);
        return means[size_t(k)][size_t(j)];
      },
      64, kClosedFormBudget);
}

}  // namespace
}  // namespace lampyris
