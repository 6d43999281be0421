// Issue 29, acceptance line 3: generated light guides of clear PMMA (ior 1.49) traced.
//
// (a) A straight Ø 6 x 100 mm guide without prisms, a 0.5 mm Lambertian die 1 µm in front of its
//     input face: every ray enters the face (the die is 2.5 mm inside its rim) and is refracted
//     to θ_in ≤ θc = asin(1/1.49) = 42.2° from the axis, so it meets the wall at 90° − θ_in ≥
//     47.8° > θc: all the light is guided by total internal reflection, keeps its angle to the
//     axis, and leaves through the end face at the angle it entered. The forward hemisphere (one
//     far-field bin) then holds ∫ (1−R)² τ / (1 − R² τ²) dP over the Lambertian input,
//     R = R(θ) (unpolarised Fresnel), τ = exp(−α L / cos θ_in), dP = 2 sin θ cos θ dθ.
// (b) Prisms at 40° to the axis: light along the axis meets a prism face at 50° > θc, is
//     reflected to (cos 80°, −sin 80°) in the plane of the axis and the prisms' side, and leaves
//     the opposite wall; the wall's tangent along the axis keeps n · cos 80° (Snell along the
//     rod's generatrix), so the extracted light lies on V = asin(1.49 cos 80°) = 15.0° of a far
//     field whose axis is the lit side and whose up is the guide's axis, for every H. A ray at
//     γ to the axis, heading toward the prisms, leaves at T = cos γ cos 80° − c sin 80° (c ≤ sin γ
//     its component toward them), so a ±2° source (inside γ ≤ 1.34°) puts the first reflections
//     between V = 13.0° and 15.0° (a ±10° one spreads them over 5°..15° and peaks near 7°: the
//     rays that reach a prism are those heading toward it). Its 4 x 4 mm die reaches the 1 mm
//     deep prisms' zone (2 mm off the axis). The V profile's peak is compared with 15.0° within
//     two 1° bins.
// (c) A 200 mm guide with `uniform: true` prisms (pitch 1 mm), and the same guide with one
//     constant depth: an illuminance receiver (photon binning) 0.5 mm above the lit side (the
//     wall opposite the prisms, where the extracted light leaves), cells of 10 mm along the guide
//     over 10..190 mm (the prisms span 5.5..194.5 mm), wide enough across to catch the fan the
//     round wall spreads. A cell's illuminance is the flux leaving that 10 mm of the guide toward
//     the viewer, which is the lit side's mean luminance there times a factor common to every
//     segment (the same exit angles): its min/max is the luminance uniformity.
// Fixed seeds; confidences in each test.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "cli.h"
#include "fresnel_formula.h"
#include "lampyris/core/statistics.h"
#include "test_dir.h"
#include "trace_harness.h"

namespace lampyris {
namespace {

constexpr double kPi = std::numbers::pi, kIor = 1.49;

std::string guideScene(const std::string& guide, const std::string& material, const std::string& source,
                       const std::string& detectors, const std::string& trace = "{max_bounces: 100000}") {
  return "version: 1\n"
         "materials:\n  pmma: " +
         material + "\ngeometry:\n  - " + guide + "\nsources:\n  - " + source + "\ndetectors:\n" + detectors +
         "trace: " + trace + "\n";
}

const std::string kDieAtInputFace =
    "{name: led, position: [-0.001, 0, 0], axis: [1, 0, 0], up: [0, 0, 1], emitter_mm: [0.5, 0.5], flux_lm: 10, "
    "distribution: lambertian, spectrum: {peak_nm: 555, fwhm_nm: 10}}";

TEST(LightGuideOptics, StraightGuideDeliversFresnelAndAbsorption) {
  const double L = 100, tau = 0.9;  // internal transmittance over the guide's length
  const double alpha = -std::log(tau) / L;
  const std::string yaml = guideScene(
      "{generate: light_guide, name: Guide, path_mm: [[0, 0, 0], [100, 0, 0]], diameter_mm: 6, "
      "material: pmma}",
      "{type: dielectric, ior: 1.49, internal_transmittance: {value: 0.9, thickness_mm: 100}}", kDieAtInputFace,
      "  intensity: {axis: [1, 0, 0], up: [0, 0, 1], h_deg: [0, 0, 180], v_deg: [0, 0, 180]}\n");
  const long passes = 8;
  const auto run = testing::traceScene(testing::testDir("light_guide_plain"), yaml, 100000, passes, 29);
  double predicted = 0;  // quadrature over the Lambertian input
  const int steps = 20000;
  for (int i = 0; i < steps; ++i) {
    const double te = (i + 0.5) / steps * kPi / 2, ti = std::asin(std::sin(te) / kIor);
    const double R = testing::unpolarisedFresnel(te * 180 / kPi, kIor), t = std::exp(-alpha * L / std::cos(ti));
    predicted += (1 - R) * (1 - R) * t / (1 - R * R * t * t) * 2 * std::sin(te) * std::cos(te) * (kPi / 2 / steps);
  }
  const double emitted = run.summary.energy.emitted / passes;
  const double out = run.grid.intensity(0, 0) * run.grid.binSolidAngle(0, 0) / emitted;
  const double sigma = run.grid.relNoise[0] * out;
  std::printf("straight guide: %.5f of the light out of the end face, predicted %.5f (sigma %.5f)\n", out, predicted,
              sigma);
  // One comparison at a false-failure rate of 1e-3 (Student t of the passes' spread).
  EXPECT_LE(std::abs(out - predicted), familyThreshold(1, passes - 1) * sigma);
  EXPECT_EQ(run.summary.energy.bounceLimit, 0);
}

TEST(LightGuideOptics, ExtractedLightLeavesAtThePrismsRefractedAngle) {
  const double expectedV = std::asin(kIor * std::cos(2 * 40 * kPi / 180)) * 180 / kPi;  // 15.0°
  const std::string narrow =
      "IESNA:LM-63-2002\n[TEST] 2 degree cone\nTILT=NONE\n1 -1 1 4 1 1 2 0 0 0\n1 1 0\n"
      "0 1 2 2.5\n0\n1000 1000 1000 0\n";
  const auto dir = testing::testDir("light_guide_prism_angle");
  testing::writeText(dir / "cone.ies", narrow);
  const std::string yaml = guideScene(
      "{generate: light_guide, name: Guide, path_mm: [[0, 0, 0], [100, 0, 0]], diameter_mm: 6, "
      "prisms: {pitch_mm: 3, depth_mm: 1.0, angle_deg: 40, side: [0, 0, -1]}, material: pmma}",
      "{type: dielectric, ior: 1.49}",
      "{name: led, position: [-0.001, 0, 0], axis: [1, 0, 0], up: [0, 0, 1], emitter_mm: [4, 4], flux_lm: 10, "
      "distribution: {ies: cone.ies}, spectrum: {peak_nm: 555, fwhm_nm: 10}}",
      "  intensity: {axis: [0, 0, 1], up: [1, 0, 0], h_deg: [-89.5, 89.5, 1], v_deg: [-60, 60, 1]}\n");
  const auto run = testing::traceScene(dir, yaml, 200000, 4, 29);
  const IntensityGrid& g = run.grid;
  // The flux in each V row (all H): the extracted light's cone about the axis is one row.
  int peak = 0;
  std::vector<double> row(size_t(g.v.count()), 0.0);
  for (int iv = 0; iv < g.v.count(); ++iv) {
    for (int ih = 0; ih < g.h.count(); ++ih) row[size_t(iv)] += g.intensity(ih, iv) * g.binSolidAngle(ih, iv);
    if (row[size_t(iv)] > row[size_t(peak)]) peak = iv;
  }
  std::printf("prisms at 40 deg: peak at V = %.1f deg (expected %.2f), %.3f lm in its row, %.3f lm either side\n",
              g.v.at(peak), expectedV, row[size_t(peak)], row[size_t(std::max(peak - 3, 0))]);
  // The peak row holds several times its neighbours three bins away (noise ~1 %): no chance
  // of a noise-made peak.
  EXPECT_LE(std::abs(g.v.at(peak) - expectedV), 2.0);
}

struct Segments {
  std::vector<double> lux, relNoise;
  [[nodiscard]] double minOverMax() const {
    return *std::min_element(lux.begin(), lux.end()) / *std::max_element(lux.begin(), lux.end());
  }
};

// The receiver's cells from its CSV (u_mm,v_mm,illuminance_lx,rel_noise,...), one column whose
// rows run from its top (+up, the guide's far end) down: returned from the input end on.
Segments readSegments(const std::string& csv) {
  Segments s;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<double> f;
    std::istringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) f.push_back(std::stod(c));
    s.lux.push_back(f.at(2));
    s.relNoise.push_back(f.at(3));
  }
  std::reverse(s.lux.begin(), s.lux.end());
  std::reverse(s.relNoise.begin(), s.relNoise.end());
  return s;
}

Segments litSide(const std::string& name, const std::string& prisms) {
  const auto dir = testing::testDir("light_guide_" + name);
  const std::string yaml = guideScene(
      "{generate: light_guide, name: Guide, path_mm: [[0, 0, 0], [200, 0, 0]], diameter_mm: 6, prisms: " + prisms +
          ", material: pmma, tessellation: {chordal_mm: 0.01, angular_deg: 5}}",
      "{type: dielectric, ior: 1.49, internal_transmittance: {value: 0.95, thickness_mm: 100}}", kDieAtInputFace,
      "  illuminance:\n    - {name: lit, rectangle: {center: [100, 0, 3.5], normal: [0, 0, -1], up: [1, 0, 0], "
      "size: [40, 180]}, pixels: [1, 18], method: photons}\n",
      "{max_bounces: 100000, photons_per_pass: 250000, min_passes: 4, max_passes: 4, seed: 29}");
  const std::string scene = testing::writeText(dir / "scene.yaml", yaml);
  const auto run = testing::runLampyris("run " + scene + " --target-noise 0 --out " + (dir / "out").string(), dir);
  EXPECT_EQ(run.exitCode, 0) << run.err;
  Segments s = readSegments(testing::slurp(dir / "out" / "illuminance_lit.csv"));
  std::printf("%s: lit side in 10 mm segments (lx):", name.c_str());
  for (size_t i = 0; i < s.lux.size(); ++i) std::printf(" %.0f", s.lux[i]);
  std::printf("\n  min/max %.3f, worst cell noise %.3f\n", s.minOverMax(),
              *std::max_element(s.relNoise.begin(), s.relNoise.end()));
  return s;
}

TEST(LightGuideOptics, UniformPrismsLightTheGuideEvenly) {
  const Segments uniform = litSide("uniform", "{pitch_mm: 1, uniform: true, angle_deg: 45, side: [0, 0, -1]}");
  ASSERT_EQ(uniform.lux.size(), 18u);
  // The acceptance. The flux model's constants were calibrated on this very guide
  // (docs/design.md, "Light guide"), so this holds the design to its calibration rather than
  // testing the model elsewhere. Measured 0.653 (seed 29); the ratio of two cells of 1.2 %
  // noise has 1.7 %, so 0.6 lies 4.7σ below it.
  EXPECT_GE(uniform.minOverMax(), 0.6);
  const Segments constant = litSide("constant", "{pitch_mm: 1, depth_mm: 0.25, angle_deg: 45, side: [0, 0, -1]}");
  ASSERT_EQ(constant.lux.size(), 18u);
  // Constant depths: the first prisms empty the full zone and the steep rays, the first 20 mm
  // are brightest (0.38 measured); the uniform design is the more even.
  EXPECT_GT(constant.lux.front(), constant.lux.back());
  EXPECT_GT(uniform.minOverMax(), constant.minOverMax());
}

}  // namespace
}  // namespace lampyris
