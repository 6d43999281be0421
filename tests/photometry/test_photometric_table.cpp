// PhotometricTable against analytic answers: Lambertian tables integrate to π·I0, the angle
// systems map to the local frame as documented, symmetric tables expand as LM-63 says.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "lampyris/photometry/photometric_table.h"

namespace lampyris {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180;

std::vector<double> range(double a, double b, double step) {
  std::vector<double> r;
  for (int i = 0; a + i * step <= b + 1e-9; ++i) r.push_back(a + i * step);
  return r;
}

PhotometricTable makeTable(PhotometricType type, std::vector<double> h, std::vector<double> v,
                           const std::function<double(double, double)>& f) {
  PhotometricTable t;
  t.type = type;
  t.horizontalDeg = std::move(h);
  t.verticalDeg = std::move(v);
  for (double hd : t.horizontalDeg)
    for (double vd : t.verticalDeg) t.candela.push_back(f(hd, vd));
  EXPECT_EQ(checkTableShape(t), "") << t.toString();
  return t;
}

// ∫ I dΩ by brute force over (θ, φ) about the local z axis: an independent second method.
double sphereQuadrature(const PhotometricTable& t, int n) {
  double sum = 0;
  const double dth = kPi / n, dph = kPi / n;
  for (int i = 0; i < n; ++i) {
    const double th = (i + 0.5) * dth;
    for (int j = 0; j < 2 * n; ++j) {
      const double ph = (j + 0.5) * dph;
      sum += t.intensity({std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)}) * std::sin(th);
    }
  }
  return sum * dth * dph;
}

}  // namespace

// I = I0 cos γ on a 1° type C grid. Linear interpolation of cos γ errs by at most h²/8 · I0 per
// point (|f''| ≤ I0), so the integral is within 2π · h²/8 · I0 of π·I0: relative h²/4 = 7.6e-5.
TEST(PhotometricTable, LambertianTypeCIntegratesToPiI0) {
  const double i0 = 1234.5, h = 1 * kDeg;
  const auto t =
      makeTable(PhotometricType::C, {0}, range(0, 90, 1), [&](double, double g) { return i0 * std::cos(g * kDeg); });
  EXPECT_NEAR(t.integratedLumens(), kPi * i0, kPi * i0 * h * h / 4);
  // The exact-interpolant integral agrees with brute-force quadrature of intensity().
  EXPECT_NEAR(sphereQuadrature(t, 720), t.integratedLumens(), 1e-4 * t.integratedLumens());
}

// The same Lambertian emitter about the photometric axis in types A and B: I = I0 · z, and
// z = cos V cos H in both systems. Bilinear in (H, V) on a 1° grid: each factor errs by h²/8.
TEST(PhotometricTable, LambertianTypesAAndBIntegrateToPiI0) {
  const double i0 = 50, h = 1 * kDeg;
  for (auto type : {PhotometricType::A, PhotometricType::B}) {
    const auto t = makeTable(type, range(-90, 90, 1), range(-90, 90, 1),
                             [&](double hd, double vd) { return i0 * std::cos(hd * kDeg) * std::cos(vd * kDeg); });
    EXPECT_NEAR(t.integratedLumens(), kPi * i0, kPi * i0 * 2 * h * h / 4) << toString(type);
    EXPECT_NEAR(sphereQuadrature(t, 720), t.integratedLumens(), 1e-4 * t.integratedLumens()) << toString(type);
    // Away from nodes the interpolated intensity is I0·z to the same h²/4 relative bound.
    for (const Vec3d d : {Vec3d{0.3, 0.2, 0.9327379}, Vec3d{-0.6, 0.5, 0.6244998}, Vec3d{0.1, -0.7, 0.7071068}}) {
      EXPECT_NEAR(t.intensity(d), i0 * d.z, i0 * h * h / 2) << toString(type) << " " << d.toString();
    }
    EXPECT_EQ(t.intensity({0, 0, -1}), 0) << "behind the luminaire the table holds nothing";
  }
}

// Each system's formulas (photometric_table.h) put a table node exactly where the header says.
TEST(PhotometricTable, AngleSystemsMapToTheLocalFrame) {
  auto f = [](double hd, double vd) { return 1000 + 7 * hd + 3 * vd; };  // distinct everywhere
  const auto a = makeTable(PhotometricType::A, range(-90, 90, 10), range(-90, 90, 10), f);
  const auto b = makeTable(PhotometricType::B, range(-90, 90, 10), range(-90, 90, 10), f);
  const auto c = makeTable(PhotometricType::C, range(0, 350, 10), range(0, 180, 10), f);
  const double h = 30 * kDeg, v = 20 * kDeg;
  // Type A = vertical_polar: d = (cos V sin H, sin V, cos V cos H).
  EXPECT_NEAR(a.intensity({std::cos(v) * std::sin(h), std::sin(v), std::cos(v) * std::cos(h)}), f(30, 20), 1e-9);
  // Type B = horizontal_polar: d = (sin H, cos H sin V, cos H cos V).
  EXPECT_NEAR(b.intensity({std::sin(h), std::cos(h) * std::sin(v), std::cos(h) * std::cos(v)}), f(30, 20), 1e-9);
  // Type C: d = (sin γ cos C, sin γ sin C, cos γ).
  EXPECT_NEAR(c.intensity({std::sin(v) * std::cos(h), std::sin(v) * std::sin(h), std::cos(v)}), f(30, 20), 1e-9);
  // Landmarks: type A up is V = +90; type C x is the C0 half-plane at γ = 90, y the C90 one.
  EXPECT_NEAR(a.intensity({0, 1, 0}), f(0, 90), 1e-9);
  EXPECT_NEAR(c.intensity({1, 0, 0}), f(0, 90), 1e-9);
  EXPECT_NEAR(c.intensity({0, 1, 0}), f(90, 90), 1e-9);
  EXPECT_NEAR(c.intensity({0, -1, 0}), f(270, 90), 1e-9);
  // Between the last plane (350) and 360 the full table closes onto the 0 plane.
  EXPECT_NEAR(c.intensityAt(355, 30), 0.5 * (f(350, 30) + f(0, 30)), 1e-9);
}

// LM-63 symmetry rules: quadrant, bilateral (both planes), left-right for types A/B.
TEST(PhotometricTable, SymmetricTablesExpand) {
  auto f = [](double hd, double vd) { return 100 + hd + 0.5 * vd; };
  const auto quad = makeTable(PhotometricType::C, range(0, 90, 15), range(0, 90, 15), f);
  EXPECT_EQ(quad.symmetry(), HorizontalSymmetry::Quadrant);
  for (double c : {30.0, 150.0, 210.0, 330.0}) EXPECT_NEAR(quad.intensityAt(c, 45), f(30, 45), 1e-12) << c;
  const auto c0 = makeTable(PhotometricType::C, range(0, 180, 15), range(0, 90, 15), f);
  EXPECT_EQ(c0.symmetry(), HorizontalSymmetry::PlaneC0C180);
  EXPECT_NEAR(c0.intensityAt(300, 45), f(60, 45), 1e-12);
  const auto c90 = makeTable(PhotometricType::C, range(90, 270, 15), range(0, 90, 15), f);
  EXPECT_EQ(c90.symmetry(), HorizontalSymmetry::PlaneC90C270);
  EXPECT_NEAR(c90.intensityAt(30, 45), f(150, 45), 1e-12);  // mirror C -> 180 - C
  EXPECT_NEAR(c90.intensityAt(330, 45), f(210, 45), 1e-12);
  const auto lr = makeTable(PhotometricType::A, range(0, 90, 15), range(-90, 90, 15), f);
  EXPECT_EQ(lr.symmetry(), HorizontalSymmetry::LeftRight);
  EXPECT_NEAR(lr.intensityAt(-45, 30), f(45, 30), 1e-12);
  // A uniform 1 cd table covers the solid angle its symmetry implies.
  auto one = [](double, double) { return 1.0; };
  EXPECT_NEAR(makeTable(PhotometricType::C, range(0, 90, 15), range(0, 90, 15), one).integratedLumens(), 2 * kPi,
              1e-12);
  EXPECT_NEAR(makeTable(PhotometricType::C, range(90, 270, 15), range(0, 180, 15), one).integratedLumens(), 4 * kPi,
              1e-12);
  EXPECT_NEAR(makeTable(PhotometricType::A, range(0, 90, 15), range(-90, 90, 15), one).integratedLumens(), 2 * kPi,
              1e-12);
  EXPECT_NEAR(makeTable(PhotometricType::B, range(-90, 90, 15), range(0, 90, 15), one).integratedLumens(), kPi, 1e-12);
}

TEST(PhotometricTable, ShapeChecksNameTheProblem) {
  auto t = makeTable(PhotometricType::C, range(0, 90, 15), range(0, 90, 15), [](double, double) { return 1.0; });
  auto bad = t;
  bad.horizontalDeg = range(0, 45, 7.5);
  EXPECT_NE(checkTableShape(bad).find("the type C symmetries of LM-63"), std::string::npos) << checkTableShape(bad);
  bad = t;
  bad.candela[3] = -1;
  EXPECT_NE(checkTableShape(bad).find("found candela value -1"), std::string::npos);
  bad = t;
  bad.verticalDeg[2] = bad.verticalDeg[1];
  EXPECT_NE(checkTableShape(bad).find("strictly increasing"), std::string::npos);
  bad = t;
  bad.type = PhotometricType::A;
  bad.horizontalDeg = {0};
  bad.candela.resize(bad.verticalDeg.size());
  EXPECT_NE(checkTableShape(bad).find("at least 2 for type A"), std::string::npos);
}

}  // namespace lampyris
