// Issue 29, acceptance line 1: a generated faceted reflector puts the light of the LED at its
// focus into the facets' design window. The reflector's light is told from the LED's own by
// tracing the scene twice with the same seed: once with a mirror cup, once with the cup black
// (an absorber of the same shape, so the direct light it blocks is blocked in both); the
// difference of the two far fields is the light the cup reflects. The fraction of it inside the
// window is compared with what the reflector does with the light (the window it is designed
// for), the second trace's window with the analytic Lambertian far field of the die.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "lambertian_grid.h"
#include "test_dir.h"
#include "trace_harness.h"

namespace lampyris {
namespace {

constexpr double kFluxLm = 100;
constexpr long kPhotons = 400000, kPasses = 5;

// The design window of every facet (aim ± spread/2), grown by how far a ray may leave it: the
// die's half-diagonal 0.15·√2 mm seen from the nearest lit facet point (the die emits forward,
// so the cup is lit where z ≥ 0 on the paraboloid, at r ≥ 2f, 2f = 16 mm from the focus):
// atan(0.212 / 16) = 0.76°; plus the facets' own leak from their least-squares surface, under
// 0.3° (tests/cad/test_generate_reflector.cpp). A bin counts as inside when it overlaps the
// grown window (1° bins centred on whole degrees).
constexpr double kGrowDeg = 0.76 + 0.3;

struct Window {
  double h0, h1, v0, v1;  // degrees
  [[nodiscard]] bool overlapsBin(double h, double v, double half) const {
    return h + half > h0 - kGrowDeg && h - half < h1 + kGrowDeg && v + half > v0 - kGrowDeg && v - half < v1 + kGrowDeg;
  }
};

std::string cupScene(const std::string& aim, const std::string& material) {
  return "version: 1\n"
         "materials:\n  cup: " +
         material +
         "\n"
         "sources:\n  - {name: led1, type: led, position: [0, 0, 0], axis: [0, 0, 1], up: [0, 1, 0], "
         "emitter_mm: [0.3, 0.3], flux_lm: " +
         std::to_string(kFluxLm) +
         ", distribution: lambertian, spectrum: {peak_nm: 555, fwhm_nm: 30}}\n"
         "geometry:\n  - {generate: reflector, name: Cup, source: led1, focal_mm: 8, aperture_mm: [60, 60], "
         "facets: [4, 4], spread_deg: [20, 8], aim_deg: " +
         aim +
         ", material: cup}\n"
         "detectors:\n  intensity: {axis: [0, 0, 1], up: [0, 1, 0], h_deg: [-60, 60, 1], v_deg: [-60, 60, 1], "
         "convention: vertical_polar}\n";
}

struct CupLight {
  double reflectedLm = 0;        // all the light the cup reflects (escaped, mirror less black)
  double inWindowLm = 0;         // of it, in the bins overlapping the grown window
  double directInWindowLm = 0;   // the black cup's far field in the window
  double lambertInWindowLm = 0;  // the die's analytic Lambertian far field in the window
  double escapedLm = 0;          // everything the mirror scene sends out
  bool peakInWindow = false, reflectedPeakInWindow = false;
  double peakH = 0, peakV = 0;
};

CupLight measureCup(const std::string& name, const std::string& aim, const Window& w) {
  const auto dir = testing::testDir(name);
  // The same seed for both: the photons leave the die alike, so the direct light cancels closely.
  const auto mirror = testing::traceScene(dir, cupScene(aim, "{type: mirror, reflectance: 1}"), kPhotons, kPasses, 29);
  const auto black = testing::traceScene(dir, cupScene(aim, "{type: absorber}"), kPhotons, kPasses, 29);
  const IntensityGrid lambert = testing::lambertianGrid(black.scene, kFluxLm);
  const IntensityGrid& g = mirror.grid;
  CupLight out;
  out.escapedLm = mirror.summary.energy.escaped / kPasses;
  out.reflectedLm = (mirror.summary.energy.escaped - black.summary.energy.escaped) / kPasses;
  double peak = -1, reflectedPeak = -1;
  for (int iv = 0; iv < g.v.count(); ++iv)
    for (int ih = 0; ih < g.h.count(); ++ih) {
      const size_t i = g.index(ih, iv);
      const double omega = g.binSolidAngle(ih, iv), reflected = g.Y[i] - black.grid.Y[i];
      const bool inside = w.overlapsBin(g.h.at(ih), g.v.at(iv), g.h.step / 2);
      if (inside) {
        out.inWindowLm += reflected * omega;
        out.directInWindowLm += black.grid.Y[i] * omega;
        out.lambertInWindowLm += lambert.Y[i] * omega;
      }
      if (g.Y[i] > peak) peak = g.Y[i], out.peakInWindow = inside, out.peakH = g.h.at(ih), out.peakV = g.v.at(iv);
      if (reflected > reflectedPeak) reflectedPeak = reflected, out.reflectedPeakInWindow = inside;
    }
  std::printf(
      "%s: reflected %.3f lm of %.3f escaped, %.3f lm (%.2f %%) in the window; direct in window %.3f lm "
      "(Lambertian %.3f); peak %.0f cd at (%g, %g)\n",
      name.c_str(), out.reflectedLm, out.escapedLm, out.inWindowLm, 100 * out.inWindowLm / out.reflectedLm,
      out.directInWindowLm, out.lambertInWindowLm, peak, out.peakH, out.peakV);
  return out;
}

// The checks both cases share. The fraction's noise: about 7·10⁵ reflected photons, binomial σ of
// a fraction near 0.9 about 0.03 %, far below the 85 % bound's distance from what is measured.
void expectTheWindowHoldsTheLight(const CupLight& c) {
  // Reflectance 1 and no absorber: every photon leaves (conservation), within 0.5 %.
  EXPECT_NEAR(c.escapedLm, kFluxLm, 0.005 * kFluxLm);
  // Most of the LED's light reaches the cup (it is lit beyond about 45° off the axis).
  EXPECT_GT(c.reflectedLm, 0.3 * kFluxLm);
  EXPECT_GE(c.inWindowLm / c.reflectedLm, 0.85);
  EXPECT_TRUE(c.peakInWindow) << "peak at (" << c.peakH << ", " << c.peakV << ")";
  EXPECT_TRUE(c.reflectedPeakInWindow);
  // The black cup's window holds the die's direct light, which the cup does not block there:
  // the analytic Lambertian within 2 % (its photons' noise, about 0.3 %, and the bins' edges).
  EXPECT_NEAR(c.directInWindowLm, c.lambertInWindowLm, 0.02 * c.lambertInWindowLm);
}

TEST(ReflectorOptics, FacetsPutTheLedsLightIntoTheirWindow) {
  const CupLight c = measureCup("reflector_optics_centred", "[0, 0]", {-10, 10, -4, 4});
  expectTheWindowHoldsTheLight(c);
}

TEST(ReflectorOptics, AimedFacetsMoveTheWindow) {
  const Window aimed{-5, 15, -9, -1};
  const CupLight c = measureCup("reflector_optics_aimed", "[5, -5]", aimed);
  expectTheWindowHoldsTheLight(c);
  EXPECT_GT(c.peakH, 0);  // the peak moved right and down with the aim
  EXPECT_LT(c.peakV, 0);
}

}  // namespace
}  // namespace lampyris
