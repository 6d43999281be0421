// Issue 29, acceptance line 2: a generated pillow lens (30 x 30 mm, pitch 3 x 3, 2 mm thick,
// index 1.49, spread 40 x 15 degrees) spreads collimated light into its window. The light is
// the sun at normal incidence (type: sun, along the lens's normal), its disk shrunk to 0.01° so
// that it is collimated to far below the far field's 0.5° bins: it grows the window by 0.005°,
// which no bin resolves, so the window counted is the bins wholly inside ±20° x ±7.5° (the
// grid's bin edges fall on the window's edges). The far field is traced on ±60° in H and V.
//
// The sun lights a disk covering the scene's bounding sphere, wider than the lens: the photons
// that miss the lens leave along the sunlight, into the far field's central bins (inside the
// window). They are taken out by their expected flux, the sun's total less E·A that the lens's
// 30 x 30 mm footprint intercepts (E = 100 000 lx, normal incidence: 90 lm exactly). Their
// count is binomial: about 1.6·10⁶ photons, 37 % missing, σ ≈ 600 photons ≈ 0.06 % of the
// transmitted light, so the fraction in the window is known to ~0.1 %, far inside the distance
// between the 85 % bound and what is measured. Fixed seed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "lampyris/trace/lights/light.h"
#include "test_dir.h"
#include "trace_harness.h"

namespace lampyris {
namespace {

constexpr long kPhotons = 400000, kPasses = 4;
constexpr double kSunLx = 100000, kLensAreaM2 = 0.030 * 0.030;
constexpr double kHalfH = 20, kHalfV = 7.5;  // the window: half the spread, degrees

std::string lensScene(const std::string& face) {
  return "version: 1\n"
         "materials:\n  pmma: {type: dielectric, ior: 1.49}\n"
         "geometry:\n  - {generate: pillow_lens, name: Lens, plane: {center: [0, 0, 0], normal: [0, 0, 1], "
         "up: [0, 1, 0]}, size_mm: [30, 30], thickness_mm: 2, pitch_mm: [3, 3], spread_deg: [40, 15], face: " +
         face +
         ", material: pmma}\n"
         "sources:\n  - {name: sun, type: sun, direction: [0, 0, 1], illuminance_lx: 100000, "
         "angular_diameter_deg: 0.01, spectrum: {file: line.csv}}\n"
         "detectors:\n  intensity: {axis: [0, 0, 1], up: [0, 1, 0], h_deg: [-59.75, 59.75, 0.5], "
         "v_deg: [-59.75, 59.75, 0.5], convention: vertical_polar}\n";
}

struct LensLight {
  double sunLm = 0;          // all the sun's light, lens or not
  double farFieldLm = 0;     // all the far field on the ±60° grid
  double transmittedLm = 0;  // of it, the light through the lens (the misses taken out)
  double inWindowLm = 0;     // of that, in the window
  double middleHLm = 0;      // in the window's middle half along H (|H| < 10°), likewise V
  double middleVLm = 0;
};

LensLight measureLens(const std::string& face) {
  const auto dir = testing::testDir("pillow_optics_" + face);
  testing::writeText(dir / "line.csv", "nm,value\n555,1\n555.25,1\n");
  const auto run = testing::traceScene(dir, lensScene(face), kPhotons, kPasses, 29);
  const IntensityGrid& g = run.grid;
  LensLight out;
  out.sunLm = LightSampler(run.scene).totalFluxLm();
  for (int iv = 0; iv < g.v.count(); ++iv)
    for (int ih = 0; ih < g.h.count(); ++ih) {
      const double lm = g.Y[g.index(ih, iv)] * g.binSolidAngle(ih, iv);
      out.farFieldLm += lm;
      const double h = std::abs(g.h.at(ih)), v = std::abs(g.v.at(iv));
      if (h > kHalfH || v > kHalfV) continue;
      out.inWindowLm += lm;
      if (h < kHalfH / 2) out.middleHLm += lm;
      if (v < kHalfV / 2) out.middleVLm += lm;
    }
  const double missedLm = out.sunLm - kSunLx * kLensAreaM2;
  out.transmittedLm = out.farFieldLm - missedLm;
  out.inWindowLm -= missedLm;  // the misses land in the central bins: in every middle too
  out.middleHLm -= missedLm;
  out.middleVLm -= missedLm;
  std::printf(
      "pillow lens, %s face: sun %.3f lm, far field %.3f lm, through the lens %.3f lm (%.2f %% of the 90 lm "
      "on it), %.3f lm (%.2f %%) in the window, middle halves H %.3f V %.3f of it\n",
      face.c_str(), out.sunLm, out.farFieldLm, out.transmittedLm, 100 * out.transmittedLm / 90, out.inWindowLm,
      100 * out.inWindowLm / out.transmittedLm, out.middleHLm / out.inWindowLm, out.middleVLm / out.inWindowLm);
  return out;
}

void expectTheWindowHoldsTheLight(const LensLight& l) {
  const double onLens = kSunLx * kLensAreaM2;  // 90 lm
  // Through two faces of index 1.49 at normal incidence the transmittance is (1 − R)², R =
  // (0.49 / 2.49)² = 3.9 %: 92.4 %; the pillows' tilted faces reflect a little more, light
  // reflected twice inside adds a little back. It cannot pass 1 − R = 96.1 %: what the first
  // face reflects (never less than R) goes back toward the sun, and nothing else is there.
  EXPECT_GT(l.transmittedLm, 0.88 * onLens);
  EXPECT_LT(l.transmittedLm, 0.961 * onLens);
  EXPECT_GE(l.inWindowLm / l.transmittedLm, 0.85);
  // And the window is filled, not just hit: the deflection is linear in position across each
  // evenly lit pillow, so the light is even in H and in V and each middle half holds half of it
  // (within 0.05: the coupling of H and V on the pillows' other lines, a few per cent).
  EXPECT_NEAR(l.middleHLm / l.inWindowLm, 0.5, 0.05);
  EXPECT_NEAR(l.middleVLm / l.inWindowLm, 0.5, 0.05);
}

class PillowOptics : public ::testing::TestWithParam<const char*> {};

TEST_P(PillowOptics, PillowsSpreadCollimatedLightIntoTheirWindow) {
  expectTheWindowHoldsTheLight(measureLens(GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Faces, PillowOptics, ::testing::Values("inner", "outer"),
                         [](const ::testing::TestParamInfo<const char*>& face) { return std::string(face.param); });

}  // namespace
}  // namespace lampyris
