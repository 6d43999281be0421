// Stress: coincident and overlapping faces. Two mirrors in the same plane (triangulated
// differently, so their edges cross), two closed mirror boxes on top of each other, two
// overlapping mirror boxes, and two overlapping clear dielectric boxes. No NaN, no photon stuck
// at the bounce limit where it should get out, no light through a mirror, flux conserved.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "lampyris/core/sampling.h"
#include "walk_harness.h"

namespace lampyris {

namespace {

const std::string kTail =
    "sources:\n  - {name: led, position: [0, 0, 0], axis: [0, 0, 1], emitter_mm: [1, 1], flux_lm: 1, distribution: "
    "lambertian,\n"
    "     spectrum: {peak_nm: 550, fwhm_nm: 20}}\n"
    "detectors:\n  intensity: {axis: [0, 0, 1], up: [0, 1, 0], h_deg: [0, 0, 180], v_deg: [0, 0, 180]}\n";

const std::string kPerfectMirror = "materials:\n  perfect: {type: mirror, reflectance: 1.0}\n";

// Fraction of a Lambertian point emitter's flux through a rectangle parallel to it at height h,
// from the foot of the normal to its corner at (a, b): the differential-area-to-rectangle view
// factor (Howell's catalogue, B-3 form).
double viewFactorCorner(double a, double b, double h) {
  const double A = a / h, B = b / h, sa = std::sqrt(1 + A * A), sb = std::sqrt(1 + B * B);
  return (A / sa * std::atan(B / sa) + B / sb * std::atan(A / sb)) / (2 * std::numbers::pi);
}

Vec3d lambertianDirection(uint64_t i) {
  Rng rng(8, 2, i);
  const double u1 = rng.uniform(), u2 = rng.uniform();
  return sampleCosineHemisphere(u1, u2);
}

}  // namespace

// A point emitter 2 mm under two coincident 200 mm square mirrors: every ray toward the square
// reflects exactly once, straight back down; every other ray goes past the edge. The reflected
// share is the view factor of the square (binomial, 5σ: two-sided false alarm 6e-7).
TEST(StressCoincident, TwoMirrorsInOnePlaneReflectOnceAndPassNothing) {
  const auto s = testing::loadInline(testing::testDir("stress_coincident_planes"),
                                     "version: 1\ngeometry:\n"
                                     "  - {name: a, shape: {type: rectangle, center: [0, 0, 2], normal: [0, 0, -1], "
                                     "up: [0, 1, 0], size: [200, 200]}, material: perfect}\n"
                                     "  - {name: b, shape: {type: rectangle, center: [0, 0, 2], normal: [0, 0, 1], up: "
                                     "[1, 0, 0], size: [200, 200]}, material: perfect}\n" +
                                         kPerfectMirror + kTail);
  ASSERT_TRUE(s.embree);
  const long n = 200000;
  long reflected = 0, wrong = 0, through = 0, nonFinite = 0;
  double escaped = 0;
  for (long i = 0; i < n; ++i) {
    const Vec3d d = lambertianDirection(uint64_t(i));
    const auto r = testing::walkOne(s, uint64_t(i), Vec3d{0, 0, 0}, d, 100);
    nonFinite += r.nonFinite;
    escaped += r.escaped;
    const Vec3d atPlane = d * (2 / d.z);
    const bool towardSquare = std::abs(atPlane.x) < 100 && std::abs(atPlane.y) < 100;
    if (r.escapeDir.z < 0) {
      ++reflected;
      wrong += r.surfaces != 1 || !(dot(r.escapeDir, Vec3d{d.x, d.y, -d.z}) > 1 - 1e-12);
    } else if (towardSquare && std::abs(atPlane.x) < 99.99 && std::abs(atPlane.y) < 99.99) {
      ++through;  // got through the mirrors (grazing the edge within 0.01 mm is left out)
    }
  }
  EXPECT_EQ(nonFinite, 0);
  EXPECT_EQ(through, 0) << "light passed through two coincident mirrors";
  EXPECT_EQ(wrong, 0) << "a ray met a mirror more than once or left in the wrong direction";
  EXPECT_NEAR(escaped, double(n), 1e-9 * double(n));
  const double F = 4 * viewFactorCorner(100, 100, 2);
  EXPECT_LE(std::abs(double(reflected) - F * double(n)), 5 * std::sqrt(double(n) * F * (1 - F)))
      << reflected << " reflected, view factor expects " << F * double(n);
}

// Light inside closed mirror boxes whose faces coincide (the same box twice) or cross (two
// overlapping boxes, the source in their common part): not one photon may get out.
TEST(StressCoincident, CoincidentAndOverlappingClosedMirrorBoxesLeakNothing) {
  struct Case {
    const char* name;
    std::string geometry;
    Vec3d source;
  };
  for (const Case& c :
       {Case{"same box twice",
             "  - {name: a, shape: {type: box, min: [-7, -5, -3], max: [6, 4, 9]}, material: perfect}\n"
             "  - {name: b, shape: {type: box, min: [-7, -5, -3], max: [6, 4, 9]}, material: perfect}\n",
             Vec3d{0.1, 0.2, 0.3}},
        Case{"overlapping boxes",
             "  - {name: a, shape: {type: box, min: [-10, -10, -10], max: [10, 10, 10]}, material: perfect}\n"
             "  - {name: b, shape: {type: box, min: [0, -3, 2], max: [20, 20, 20]}, material: perfect}\n",
             Vec3d{5, 4, 6}}}) {
    const auto s = testing::loadInline(testing::testDir("stress_coincident_boxes"),
                                       "version: 1\ngeometry:\n" + c.geometry + kPerfectMirror + kTail);
    ASSERT_TRUE(s.embree) << c.name;
    const long n = 100000;
    long out = 0, nonFinite = 0, atLimit = 0;
    for (long i = 0; i < n; ++i) {
      Rng rng(4, 4, uint64_t(i));
      const double u1 = rng.uniform(), u2 = rng.uniform();
      const auto r = testing::walkOne(s, uint64_t(i), c.source, sampleUniformSphere(u1, u2), 20);
      out += r.escaped > 0;
      nonFinite += r.nonFinite;
      atLimit += r.limit == 1.0;
    }
    EXPECT_EQ(out, 0) << c.name << ": light escaped a closed mirror box";
    EXPECT_EQ(nonFinite, 0) << c.name;
    EXPECT_EQ(atLimit, n) << c.name << ": every photon must bounce until the limit with its whole weight";
  }
}

// Two overlapping clear dielectric boxes lit from outside: however the overlap confuses which
// solid a photon is in, it must get out again with all its weight, none stuck or leaked.
TEST(StressCoincident, OverlappingClearDielectricsConserveFlux) {
  const auto s = testing::loadInline(
      testing::testDir("stress_overlap_dielectric"),
      "version: 1\ngeometry:\n"
      "  - {name: a, shape: {type: box, min: [-10, -10, 5], max: [10, 10, 15]}, material: glass}\n"
      "  - {name: b, shape: {type: box, min: [-3, -20, 10], max: [20, 4, 25]}, material: pmma}\n"
      "materials:\n  glass: {type: dielectric, ior: 1.52}\n  pmma: {type: dielectric, ior: 1.49}\n" +
          kTail);
  ASSERT_TRUE(s.embree);
  const long n = 100000;
  long nonFinite = 0, stuck = 0;
  double escaped = 0, lost = 0;
  for (long i = 0; i < n; ++i) {
    const auto r = testing::walkOne(s, uint64_t(i), Vec3d{0, 0, 0}, lambertianDirection(uint64_t(i)), 100000);
    nonFinite += r.nonFinite;
    stuck += r.limit > 0;
    escaped += r.escaped;
    lost += r.absorbed + r.leaked;
  }
  EXPECT_EQ(nonFinite, 0);
  EXPECT_EQ(stuck, 0);
  EXPECT_EQ(lost, 0.0) << "weight absorbed or leaked in clear overlapping solids";
  EXPECT_NEAR(escaped, double(n), 1e-9 * double(n));
}

}  // namespace lampyris
