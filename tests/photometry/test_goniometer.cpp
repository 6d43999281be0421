#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "lampyris/photometry/goniometer.h"
#include "lampyris/photometry/intensity_grid.h"

namespace lampyris {

namespace {
constexpr double kDeg = std::numbers::pi / 180;
GoniometricFrame rearLamp(AngleConvention c) {
  // A rear lamp: reference axis along −y (rearward), up +z, right +x.
  return GoniometricFrame::make({0, -1, 0}, {0, 0, 1}, {1, 0, 0}, c).value();
}
}  // namespace

// Directions worked out by hand: vertical_polar (H, V) = (20, 10) is
// (cos10·sin20, sin10, cos10·cos20) in (right, up, axis).
TEST(Goniometer, HandWorkedDirections) {
  const auto f = rearLamp(AngleConvention::VerticalPolar);
  const Vec3d d = f.toDirection({20, 10});
  EXPECT_NEAR(d.x, std::cos(10 * kDeg) * std::sin(20 * kDeg), 1e-12);
  EXPECT_NEAR(d.z, std::sin(10 * kDeg), 1e-12);
  EXPECT_NEAR(d.y, -std::cos(10 * kDeg) * std::cos(20 * kDeg), 1e-12);
  const HV hv = f.toHV(d);
  EXPECT_NEAR(hv.hDeg, 20, 1e-9);
  EXPECT_NEAR(hv.vDeg, 10, 1e-9);
  // Large angles: H = -80, V = -15 round-trips in both conventions.
  for (auto c : {AngleConvention::VerticalPolar, AngleConvention::HorizontalPolar}) {
    const auto g = rearLamp(c);
    const HV back = g.toHV(g.toDirection({-80, -15}));
    EXPECT_NEAR(back.hDeg, -80, 1e-9);
    EXPECT_NEAR(back.vDeg, -15, 1e-9);
  }
}

// docs/scene-file.md (detectors): the conventions agree on the H = 0 and V = 0 lines and
// differ by about 0.6° at H = 20°, V = 10°.
TEST(Goniometer, ConventionsAgreeOnAxesAndDifferOffThem) {
  const auto vp = rearLamp(AngleConvention::VerticalPolar);
  const auto hp = rearLamp(AngleConvention::HorizontalPolar);
  for (double a : {-45.0, -10.0, 5.0, 30.0}) {
    EXPECT_NEAR(hp.toHV(vp.toDirection({a, 0})).hDeg, a, 1e-9);
    EXPECT_NEAR(hp.toHV(vp.toDirection({0, a})).vDeg, a, 1e-9);
  }
  const HV other = hp.toHV(vp.toDirection({20, 10}));
  EXPECT_NEAR(other.hDeg, std::asin(std::cos(10 * kDeg) * std::sin(20 * kDeg)) / kDeg, 1e-9);
  EXPECT_GT(std::abs(other.vDeg - 10) + std::abs(other.hDeg - 20), 0.5);
}

// The bins of a grid covering the sphere add up to 4π in both conventions.
TEST(IntensityGrid, BinsTileTheSphere) {
  for (auto c : {AngleConvention::VerticalPolar, AngleConvention::HorizontalPolar}) {
    IntensityGrid g;
    g.convention = c;
    if (c == AngleConvention::VerticalPolar) {
      g.h = {-179, 179, 2};
      g.v = {-89, 89, 2};
    } else {
      g.h = {-89, 89, 2};
      g.v = {-179, 179, 2};
    }
    g.resize();
    double total = 0;
    for (int iv = 0; iv < g.v.count(); ++iv)
      for (int ih = 0; ih < g.h.count(); ++ih) total += g.binSolidAngle(ih, iv);
    EXPECT_NEAR(total, 4 * std::numbers::pi, 1e-9);
  }
}

}  // namespace lampyris
