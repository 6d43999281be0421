// Illuminance receivers by photon binning (illuminance.h) against analytic answers. A point
// Lambertian LED at height h over a plane gives E = I₀ cos⁴θ / h²; its flux on a rectangle is the
// point-to-rectangle view factor (closed form, checked here against a fine midpoint sum), so each cell's
// expected share of the photons is exact. With a one-cell spectrum every photon carries the same
// luminous weight, so a cell's flux divided by that weight is a multinomial count: Pearson's χ²
// over the cells (and the rest of the sphere) tests the whole map at a stated significance.
// Fixed seeds throughout.
#include <gtest/gtest.h>

#include <cmath>

#include "illuminance_scenes.h"
#include "lampyris/core/statistics.h"

namespace lampyris {

namespace {

using testing::floorShares;
using testing::kFlux;
using testing::kHeight;
using testing::ledScene;
using testing::rectangleShare;
using testing::rectangleShareNumeric;
using testing::runPasses;

const std::string kFloor = testing::floorReceiver();

testing::LoadedScene load(const std::string& name, const std::string& yaml) {
  return testing::loadWithLine(name, yaml);
}

}  // namespace

TEST(Illuminance, ViewFactorClosedFormMatchesAMidpointSum) {
  for (const auto& c : {std::array<double, 4>{-400, -300, 250, 350}, {-50, 50, -50, 50}, {200, 900, -700, 10}})
    EXPECT_NEAR(rectangleShare(c[0], c[1], c[2], c[3], kHeight),
                rectangleShareNumeric(c[0], c[1], c[2], c[3], kHeight, 400), 1e-6);
  EXPECT_NEAR(rectangleShare(-1e7, 1e7, -1e7, 1e7, kHeight), 1, 1e-4);  // the whole plane
}

// Pearson's χ² over the 80 cells and the rest (80 degrees of freedom) at significance 1e-3.
TEST(Illuminance, LambertianLedOverAPlaneGivesCos4PerCell) {
  auto s = load("illuminance_cos4", ledScene(kFloor));
  ASSERT_TRUE(s.embree);
  const ReceiverSet rs(s.scene.illuminance);
  const IlluminanceTracer tracer(s.scene, *s.embree, rs);
  const long n = 400000;
  const IlluminancePass pass = tracer.tracePass(7, 0, n);
  const std::vector<double> p = floorShares();
  ASSERT_EQ(pass.cellLumens.size(), p.size());
  const double perPhoton = kFlux / double(n);
  double chi2 = 0, restObserved = double(n), restShare = 1;
  for (size_t i = 0; i < p.size(); ++i) {
    const double count = pass.cellLumens[i].Y / perPhoton, expected = double(n) * p[i];
    chi2 += (count - expected) * (count - expected) / expected;
    restObserved -= count;
    restShare -= p[i];
  }
  const double restExpected = double(n) * restShare;
  chi2 += (restObserved - restExpected) * (restObserved - restExpected) / restExpected;
  const double tail = chiSquareTail(chi2, double(p.size()));
  EXPECT_GT(tail, 1e-3) << "chi2 " << chi2 << " over " << p.size() << " dof";
  // The premise: one luminous weight per photon (else the counts above are not counts).
  double lo = INFINITY, hi = 0;
  for (const XYZ& c : pass.cellLumens) {
    lo = std::min(lo, c.Y / perPhoton - std::round(c.Y / perPhoton));
    hi = std::max(hi, c.Y / perPhoton - std::round(c.Y / perPhoton));
  }
  EXPECT_LT(hi - lo, 0.2) << "photons of unequal weight";
}

// The map in lux from the estimate: each cell within 4.5 multinomial standard errors of
// I₀·(cell-averaged cos⁴θ)/h² (false alarm < 1e-3 over the 80 cells), and the errors the run
// reports from the spread of its passes agree with the multinomial ones (their mean square
// ratio, over 80 cells × 15 degrees of freedom, within ±15 %: about 4 of its σ).
TEST(Illuminance, EstimateGivesLuxWithHonestNoise) {
  auto s = load("illuminance_estimate", ledScene(kFloor));
  ASSERT_TRUE(s.embree);
  const ReceiverSet rs(s.scene.illuminance);
  const IlluminanceTracer tracer(s.scene, *s.embree, rs);
  IlluminanceEstimate est(tracer, 3, 25000);
  runPasses(est, 16);
  const IlluminanceMap m = illuminanceMap(rs, 0, est.accumulators()[0]);
  const std::vector<double> p = floorShares();
  const double cellM2 = 0.1 * 0.1, photons = 16.0 * 25000;
  double ratio2 = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const double expectedLx = kFlux * p[i] / cellM2;
    const double binomialRel = std::sqrt((1 - p[i]) / (photons * p[i]));
    EXPECT_NEAR(m.Y[i], expectedLx, 4.5 * binomialRel * expectedLx) << "cell " << i;
    ratio2 += std::pow(m.relNoise[i] / binomialRel, 2) / double(p.size());
  }
  EXPECT_NEAR(ratio2, 1, 0.15);
  EXPECT_EQ(m.passes, 16);
  EXPECT_NEAR(m.uniformity, m.minLx / m.meanLx, 1e-12);
  double total = 0;
  for (double x : p) total += x;
  EXPECT_NEAR(m.fluxLm, kFlux * total, 4.5 * m.fluxSigmaLm);
}

// Receivers block nothing, count only light arriving on their normal side, and count what
// lands on a surface in their plane (a receiver laid on a floor, here an absorbing one).
TEST(Illuminance, ReceiversBlockNothingAndCountTheirFrontOnly) {
  const std::string receivers = kFloor +
                                "    - {name: above, rectangle: {center: [0, 0, 250], normal: [0, 0, 1], up: [0, 1, 0],"
                                " size: [300, 300]}, pixels: [1, 1]}\n"
                                "    - {name: back, rectangle: {center: [0, 0, 250], normal: [0, 0, -1], up: [0, 1, 0],"
                                " size: [300, 300]}, pixels: [1, 1]}\n";
  const std::string floor =
      "materials:\n  black: {type: absorber}\n"
      "geometry:\n  - {name: ground, shape: {type: disk, center: [0, 0, 0], normal: [0, 0, 1], radius: 5000},"
      " material: black}\n";
  auto s = load("illuminance_front", ledScene(receivers, floor));
  ASSERT_TRUE(s.embree);
  const ReceiverSet rs(s.scene.illuminance);
  const IlluminanceTracer tracer(s.scene, *s.embree, rs);
  const long n = 200000;
  const IlluminancePass pass = tracer.tracePass(11, 0, n);
  auto flux = [&](size_t r) {
    double f = 0;
    for (size_t c = rs.firstCell(r); c < rs.firstCell(r + 1); ++c) f += pass.cellLumens[c].Y;
    return f;
  };
  auto expectShare = [&](double observedLm, double share, const char* what) {
    const double sigma = kFlux * std::sqrt(share * (1 - share) / double(n));
    EXPECT_NEAR(observedLm, kFlux * share, 5 * sigma) << what;
  };
  const std::vector<double> p = floorShares();
  double floorShare = 0;
  for (double x : p) floorShare += x;
  expectShare(flux(0), floorShare, "floor receiver on the absorbing ground");
  expectShare(flux(1), rectangleShare(-150, 150, -150, 150, 250), "receiver at mid height");
  EXPECT_EQ(flux(2), 0) << "a receiver facing away counts nothing";
}

// A closed white sphere (integrating sphere, R = 100 mm, ρ = 0.8) with a Lambertian LED at its
// centre facing up. On the wall of an ideal sphere the light a Lambertian wall element reflects
// gives the same illuminance everywhere (cos θ cos θ′/d² = 1/(4R²)), so a point the LED does not
// light directly receives the multiple-reflection gain E = Φ ρ / (A (1 − ρ)), A the (tessellated)
// sphere's area; one reflection only would give ρ/(1 − ρ) = 4 times less. Five 10 × 10 mm
// receivers tangent to the wall 1 mm inside it, below the LED's plane (the bottom pole and four
// points at 30° south); 16 passes; each within 5 of the run's standard errors (t with 15 degrees
// of freedom: false alarm < 1e-3 over the five).
TEST(Illuminance, IntegratingSphereGainRhoOverOneMinusRho) {
  auto s = load("illuminance_sphere", testing::sphereScene());
  ASSERT_TRUE(s.embree);
  ASSERT_EQ(s.scene.parts.size(), 1u);
  const double areaM2 = testing::partAreaM2(s.scene.parts[0]);
  const ReceiverSet rs(s.scene.illuminance);
  const IlluminanceTracer tracer(s.scene, *s.embree, rs);
  IlluminanceEstimate est(tracer, 13, 12000);
  runPasses(est, 16);
  const double expected = kFlux * 0.8 / (areaM2 * (1 - 0.8));
  for (size_t r = 0; r < rs.size(); ++r) {
    const IlluminanceMap m = illuminanceMap(rs, r, est.accumulators()[r]);
    EXPECT_NEAR(m.Y[0], expected, 5 * m.relNoise[0] * m.Y[0]) << m.name;
  }
}

}  // namespace lampyris
