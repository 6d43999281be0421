// intensity.ldt from a far-field grid (eulumdat_grid.h): written, read back with the project's
// own EULUMDAT reader, the C-gamma table holds the grid's values at the grid's own directions.
// The directions are found here from the orientation's formulas (gamma = acos a, C = atan2(u, r))
// and the conventions' (H, V) formulas, not through the writer's frame code.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "lampyris/photometry/eulumdat.h"
#include "lampyris/photometry/eulumdat_grid.h"

namespace lampyris {

namespace {

constexpr double kDeg = std::numbers::pi / 180;

// A field bilinear in (H, V), asymmetric in both so a swapped or mirrored axis shows; the grid's
// bilinear interpolant reproduces it exactly between its points.
double bilinearField(double h, double v) { return 300 + 3 * h + 2 * v + 0.1 * h * v + 1.0 / 3.0; }

IntensityGrid makeGrid(AngleConvention c) {
  IntensityGrid g;
  g.h = {-30, 30, 2};
  g.v = {-16, 20, 2};
  g.convention = c;
  g.resize();
  for (int iv = 0; iv < g.v.count(); ++iv)
    for (int ih = 0; ih < g.h.count(); ++ih) g.Y[g.index(ih, iv)] = bilinearField(g.h.at(ih), g.v.at(iv));
  return g;
}

PhotometricTable writtenAndRead(const IntensityGrid& g) {
  auto text = writeEulumdatOfGrid(g, "test grid");
  EXPECT_TRUE(text.ok()) << text.error().toString();
  auto t = parseEulumdat(text.ok() ? *text : "", "grid.ldt");
  EXPECT_TRUE(t.ok()) << t.error().toString();
  return t.ok() ? *t : PhotometricTable{};
}

// (H, V) of the table node (C, gamma) in the grid's convention, from the formulas.
HV hvOfNode(double cDeg, double gammaDeg, AngleConvention conv) {
  const double r = std::sin(gammaDeg * kDeg) * std::cos(cDeg * kDeg),
               u = std::sin(gammaDeg * kDeg) * std::sin(cDeg * kDeg), a = std::cos(gammaDeg * kDeg);
  if (conv == AngleConvention::VerticalPolar) return {std::atan2(r, a) / kDeg, std::asin(u) / kDeg};
  return {std::asin(r) / kDeg, std::atan2(u, a) / kDeg};
}

// The format keeps the shortest decimal of each cd/klm value; reading multiplies by the stated
// flux / 1000 again: a few roundings of 1e-16 each, far inside this bound.
constexpr double kTextPrecision = 1e-12;

}  // namespace

TEST(EulumdatOfGrid, AxisHalfPlanesHoldTheGridPointsExactly) {
  for (AngleConvention conv : {AngleConvention::VerticalPolar, AngleConvention::HorizontalPolar}) {
    const IntensityGrid g = makeGrid(conv);
    const PhotometricTable t = writtenAndRead(g);
    ASSERT_EQ(t.type, PhotometricType::C);
    int checked = 0;
    for (int ih = 0; ih < g.h.count(); ++ih) {  // V = 0: C 0 toward +H (right), C 180 toward -H
      const double h = g.h.at(ih), want = g.intensity(ih, g.v.binOf(0));
      EXPECT_NEAR(t.intensityAt(h >= 0 ? 0 : 180, std::abs(h)), want, kTextPrecision * want) << "H " << h;
      ++checked;
    }
    for (int iv = 0; iv < g.v.count(); ++iv) {  // H = 0: C 90 toward +V (up), C 270 toward -V
      const double v = g.v.at(iv), want = g.intensity(g.h.binOf(0), iv);
      EXPECT_NEAR(t.intensityAt(v >= 0 ? 90 : 270, std::abs(v)), want, kTextPrecision * want) << "V " << v;
      ++checked;
    }
    EXPECT_EQ(checked, g.h.count() + g.v.count());
  }
}

TEST(EulumdatOfGrid, EveryNodeHoldsTheFieldInsideTheGridAndZeroOutsideItsBins) {
  for (AngleConvention conv : {AngleConvention::VerticalPolar, AngleConvention::HorizontalPolar}) {
    const IntensityGrid g = makeGrid(conv);
    const PhotometricTable t = writtenAndRead(g);
    const double hLast = g.h.at(g.h.count() - 1), vLast = g.v.at(g.v.count() - 1);
    int inside = 0, outside = 0;
    for (size_t ic = 0; ic < t.horizontalDeg.size(); ++ic)
      for (size_t ig = 0; ig < t.verticalDeg.size(); ++ig) {
        const HV hv = hvOfNode(t.horizontalDeg[ic], t.verticalDeg[ig], conv);
        const double got = t.candela[t.index(ic, ig)];
        if (hv.hDeg >= g.h.start && hv.hDeg <= hLast && hv.vDeg >= g.v.start && hv.vDeg <= vLast) {
          const double want = bilinearField(hv.hDeg, hv.vDeg);
          EXPECT_NEAR(got, want, 1e-9 * want) << "C " << t.horizontalDeg[ic] << " gamma " << t.verticalDeg[ig];
          ++inside;
        } else if (hv.hDeg < g.h.start - 1 || hv.hDeg > hLast + 1 || hv.vDeg < g.v.start - 1 || hv.vDeg > vLast + 1) {
          EXPECT_EQ(got, 0) << "C " << t.horizontalDeg[ic] << " gamma " << t.verticalDeg[ig];
          ++outside;
        }
      }
    EXPECT_GT(inside, 500);  // the lattice is finer than the grid: many nodes in its interior
    EXPECT_GT(outside, 100);
    // The lattice reaches past the grid's farthest bin corner from the axis (H 31, V 21).
    EXPECT_GT(t.verticalDeg.back(), std::acos(std::cos(31 * kDeg) * std::cos(21 * kDeg)) / kDeg);
  }
}

TEST(EulumdatOfGrid, StatesTheFluxItsTableHolds) {
  const IntensityGrid g = makeGrid(AngleConvention::VerticalPolar);
  const PhotometricTable t = writtenAndRead(g);
  // The intensities are stored relative to the stated lamp flux, which is the table's own
  // integral: what the file claims and what it holds agree (LORL 100 %).
  EXPECT_NEAR(t.statedLumens, t.integratedLumens(), 1e-9 * t.statedLumens);
  EXPECT_DOUBLE_EQ(t.lightOutputRatio, 1.0);
}

}  // namespace lampyris
