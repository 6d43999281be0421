// Illuminance receivers (illuminance.h) against analytic answers. A point Lambertian LED at
// height h over a plane gives E = I₀ cos⁴θ / h²; its flux on a rectangle is the point-to-
// rectangle view factor (closed form, checked here against a fine midpoint sum), so each cell's
// expected share of the photons is exact. With a one-cell spectrum every photon carries the same
// luminous weight, so a cell's flux divided by that weight is a multinomial count: Pearson's χ²
// over the cells (and the rest of the sphere) tests the whole map at a stated significance.
// Fixed seeds throughout.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "lampyris/core/statistics.h"
#include "lampyris/trace/illuminance.h"
#include "trace_harness.h"

namespace lampyris {

namespace {

constexpr double kPi = std::numbers::pi;

// Share of a point Lambertian source's flux (facing the plane, height h) on [0, x]×[0, y] of
// the plane, the source above the origin; signed for negative x or y (inclusion–exclusion).
double cornerShare(double x, double y, double h) {
  const double a = std::abs(x) / h, b = std::abs(y) / h;
  const double sa = std::sqrt(1 + a * a), sb = std::sqrt(1 + b * b);
  const double f = (a / sa * std::atan(b / sa) + b / sb * std::atan(a / sb)) / (2 * kPi);
  return (x < 0 ? -1 : 1) * (y < 0 ? -1 : 1) * f;
}
double rectangleShare(double x0, double x1, double y0, double y1, double h) {
  return cornerShare(x1, y1, h) - cornerShare(x0, y1, h) - cornerShare(x1, y0, h) + cornerShare(x0, y0, h);
}

// The same by a midpoint sum of E/Φ = cos⁴θ/(π h²) (an independent check of the closed form).
double rectangleShareNumeric(double x0, double x1, double y0, double y1, double h, int n) {
  double sum = 0;
  const double dx = (x1 - x0) / n, dy = (y1 - y0) / n;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double x = x0 + (i + 0.5) * dx, y = y0 + (j + 0.5) * dy, c2 = h * h / (h * h + x * x + y * y);
      sum += c2 * c2 / (kPi * h * h) * dx * dy;
    }
  return sum;
}

constexpr double kHeight = 500, kFlux = 1000;

// The LED 500 mm above the origin, looking down; a 0.25 nm box spectrum (one cell of the
// wavelength sampler: every photon has the same luminous weight). `receivers` and `geometry`
// are YAML list items.
std::string ledScene(const std::string& receivers, const std::string& geometry = "") {
  return "version: 1\n" + geometry +
         "sources:\n"
         "  - {name: led, position: [0, 0, 500], axis: [0, 0, -1], flux_lm: 1000, distribution: lambertian,\n"
         "     spectrum: {file: line.csv}}\n"
         "detectors:\n  illuminance:\n" +
         receivers;
}

const char* kFloor =
    "    - {name: floor, rectangle: {center: [100, -50, 0], normal: [0, 0, 1], up: [0, 1, 0], size: [1000, 800]},\n"
    "       pixels: [10, 8]}\n";

// Expected share of the flux per cell of the floor (row-major from the top-left: +y, −x).
std::vector<double> floorShares() {
  std::vector<double> p;
  const double x0 = 100 - 500, y1 = -50 + 400, d = 100;
  for (int row = 0; row < 8; ++row)
    for (int col = 0; col < 10; ++col)
      p.push_back(rectangleShare(x0 + col * d, x0 + (col + 1) * d, y1 - (row + 1) * d, y1 - row * d, kHeight));
  return p;
}

testing::LoadedScene load(const std::string& name, const std::string& yaml) {
  const auto dir = testing::testDir(name);
  testing::writeText(dir / "line.csv", "nm,value\n555,1\n555.25,1\n");
  return testing::loadInline(dir, yaml);
}

// Exactly `passes` passes on the one driver.
void runPasses(IlluminanceEstimate& estimate, long passes) {
  DriverOptions d;
  d.minPasses = d.maxPasses = passes;
  d.targetNoise = 0;
  d.maxSeconds = 1e9;
  runProgressive(estimate, d);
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
  const std::string receivers = std::string(kFloor) +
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
  std::string yaml =
      "version: 1\nmaterials:\n  white: {type: lambert, reflectance: 0.8}\n"
      "geometry:\n  - {name: sphere, shape: {type: sphere, center: [0, 0, 0], radius: 100}, material: white}\n"
      "sources:\n  - {name: led, position: [0, 0, 0], axis: [0, 0, 1], flux_lm: 1000, distribution: lambertian,\n"
      "     spectrum: {file: line.csv}}\n"
      "detectors:\n  illuminance:\n";
  for (int i = 0; i < 5; ++i) {
    const double lat = i == 0 ? -kPi / 2 : -kPi / 6, lon = i * kPi / 2;
    const Vec3d u{std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat)};
    char buf[300];
    std::snprintf(buf, sizeof buf,
                  "    - {name: w%d, rectangle: {center: [%.9f, %.9f, %.9f], normal: [%.9f, %.9f, %.9f], up: [%s],"
                  " size: [10, 10]}, pixels: [1, 1]}\n",
                  i, 99 * u.x, 99 * u.y, 99 * u.z, -u.x, -u.y, -u.z, i == 0 ? "0, 1, 0" : "0, 0, 1");
    yaml += buf;
  }
  auto s = load("illuminance_sphere", yaml);
  ASSERT_TRUE(s.embree);
  ASSERT_EQ(s.scene.parts.size(), 1u);
  double areaM2 = 0;
  const Part& sphere = s.scene.parts[0];
  for (const auto& t : sphere.triangles)
    areaM2 += length(cross(sphere.positions[t[1]] - sphere.positions[t[0]],
                           sphere.positions[t[2]] - sphere.positions[t[0]])) /
              2 * 1e-6;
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
