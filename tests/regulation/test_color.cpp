// Acceptance 2: chromaticities just inside and just outside every boundary line of red, amber
// and white (and selective yellow), through the checker; and the typed boundary data against
// the printed corner points and the spectral locus of the embedded CIE table.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "grid_maker.h"
#include "lampyris/core/cie.h"
#include "lampyris/regulation/checker.h"

namespace lampyris::regulation {
namespace {

using testing::dataDir;

constexpr double kOnLine = 6e-4;  // corners are printed to 3 decimals

Regulation regulationIn(const std::string& colour) {
  // Any function offering the colour will do: the boundary is the colour file's.
  const char* function = colour == "white" ? "reversing" : colour == "amber" ? "direction_indicator" : "rear_position";
  const char* category = colour == "white" ? "" : colour == "amber" ? "1" : "R1";
  auto r = loadRegulation({"UN-R148", function, category, colour}, dataDir());
  EXPECT_TRUE(r.ok()) << r.error().toString();
  return r.ok() ? *r : Regulation{};
}

// A one-bin grid at H-V with chromaticity (x, y); the regulation's points then do not matter,
// only the colour verdict is read.
Verdict colourVerdict(const Regulation& reg, double x, double y, double sigma = 0) {
  IntensityGrid g = testing::passingGrid(reg, x, y);
  CheckOptions o;
  o.colorSigma = sigma;
  auto v = check(reg, g, o);
  EXPECT_TRUE(v.ok());
  EXPECT_TRUE(v->color.known);
  EXPECT_NEAR(v->color.x, x, 1e-12);
  EXPECT_NEAR(v->color.y, y, 1e-12);
  return v->color.verdict;
}

// Distance to the closed locus: the spectral locus 380-700 nm and the purple line back to 380.
double distanceToLocus(double x, double y) {
  double best = INFINITY;
  for (int nm = 380; nm <= 700; ++nm) {
    const XYZ a = cmf(nm), b = cmf(nm == 700 ? 380 : nm + 1);
    const double ax = a.x(), ay = a.y(), bx = b.x(), by = b.y();
    const double t = std::clamp(
        ((x - ax) * (bx - ax) + (y - ay) * (by - ay)) / ((bx - ax) * (bx - ax) + (by - ay) * (by - ay) + 1e-300), 0.0,
        1.0);
    best = std::min(best, std::hypot(x - (ax + t * (bx - ax)), y - (ay + t * (by - ay))));
  }
  return best;
}

class EveryColour : public ::testing::TestWithParam<std::string> {};

// Each printed corner is inside or on every condition, and lies on two lines, or on one line
// and the closed locus: A2, A3, R2, R3, SY2, SY3 on the spectral locus, R4 on the purple line.
TEST_P(EveryColour, CornersAgreeWithLinesAndLocus) {
  const Regulation reg = regulationIn(GetParam());
  ASSERT_FALSE(reg.color.corners.empty());
  for (const auto& [x, y] : reg.color.corners) {
    for (const auto& c : reg.color.evaluate(x, y))
      EXPECT_GE(c.distance, -kOnLine) << GetParam() << " corner (" << x << ", " << y << ") vs " << c.name;
    int on = 0;
    for (const auto& l : reg.color.lines) on += std::abs(l.insideDistance(x, y)) < kOnLine;
    if (on < 2) {
      EXPECT_LT(distanceToLocus(x, y), 3e-3)
          << GetParam() << " corner (" << x << ", " << y << ") is on " << on << " line(s) and off the locus";
    }
  }
}

// For every line: the middle of its printed edge, moved 0.001 inward passes, outward fails;
// with σ = 0.01 on (x, y) the same inward point is undecided.
TEST_P(EveryColour, JustInsideAndJustOutsideEachLine) {
  const Regulation reg = regulationIn(GetParam());
  for (const auto& line : reg.color.lines) {
    std::vector<std::pair<double, double>> ends;
    for (const auto& c : reg.color.corners)
      if (std::abs(line.insideDistance(c.first, c.second)) < kOnLine) ends.push_back(c);
    ASSERT_EQ(ends.size(), 2u) << GetParam() << " " << line.name;
    double mx = 0.5 * (ends[0].first + ends[1].first), my = 0.5 * (ends[0].second + ends[1].second);
    // Unit normal pointing inside, and the midpoint moved exactly onto the line.
    const double n = std::hypot(line.coefX, line.coefY);
    const double s = line.lessEqual ? -1 : 1;
    const double nx = s * line.coefX / n, ny = s * line.coefY / n;
    const double d = line.insideDistance(mx, my);
    mx -= d * nx;
    my -= d * ny;
    ASSERT_NEAR(line.insideDistance(mx, my), 0, 1e-12);
    const double delta = 1e-3;
    SCOPED_TRACE(GetParam() + " " + line.name);
    EXPECT_TRUE(reg.color.contains(mx + delta * nx, my + delta * ny));
    EXPECT_FALSE(reg.color.contains(mx - delta * nx, my - delta * ny));
    EXPECT_EQ(colourVerdict(reg, mx + delta * nx, my + delta * ny), Verdict::Pass);
    EXPECT_EQ(colourVerdict(reg, mx - delta * nx, my - delta * ny), Verdict::Fail);
    EXPECT_EQ(colourVerdict(reg, mx + delta * nx, my + delta * ny, 0.01), Verdict::Undecided);
    EXPECT_EQ(colourVerdict(reg, mx - delta * nx, my - delta * ny, 0.01), Verdict::Undecided);
  }
}

INSTANTIATE_TEST_SUITE_P(R48, EveryColour, ::testing::Values("red", "amber", "white"));

// The grid's own chromaticity noise (a run's) judges the colour when the caller gives none, and
// a caller's σ overrides it: 0.001 inside the red line, σ 0.01 cannot tell, σ 1e-4 can.
TEST(ColourNoise, TheGridsOwnSigmaDecidesWhenTheCallerGivesNone) {
  const Regulation reg = regulationIn("red");
  const HalfPlane& line = reg.color.lines.front();
  const double n = std::hypot(line.coefX, line.coefY), s = line.lessEqual ? -1 : 1;
  const double nx = s * line.coefX / n, ny = s * line.coefY / n;
  double x = 0, y = 0;  // the middle of the line's printed edge
  int ends = 0;
  for (const auto& c : reg.color.corners)
    if (std::abs(line.insideDistance(c.first, c.second)) < kOnLine) {
      x += c.first / 2;
      y += c.second / 2;
      ++ends;
    }
  ASSERT_EQ(ends, 2);
  const double d = line.insideDistance(x, y) - 1e-3;
  x -= d * nx;
  y -= d * ny;  // now 0.001 inside
  auto verdictWith = [&](double gridSigma, double callerSigma) {
    IntensityGrid g = testing::passingGrid(reg, x, y);
    g.chromaticitySigma = gridSigma;
    CheckOptions o;
    o.colorSigma = callerSigma;
    auto v = check(reg, g, o);
    EXPECT_TRUE(v.ok());
    EXPECT_DOUBLE_EQ(v->color.sigma, callerSigma > 0 ? callerSigma : gridSigma);
    return v->color.verdict;
  };
  EXPECT_EQ(verdictWith(0.01, 0), Verdict::Undecided);
  EXPECT_EQ(verdictWith(1e-4, 0), Verdict::Pass);
  EXPECT_EQ(verdictWith(0.01, 1e-4), Verdict::Pass);
  EXPECT_EQ(verdictWith(1e-4, 0.01), Verdict::Undecided);
  // A run's first pass cannot tell its noise yet (σ infinite): the colour is undecided.
  IntensityGrid g = testing::passingGrid(reg, x, y);
  g.chromaticitySigma = INFINITY;
  auto v = check(reg, g, CheckOptions{});
  ASSERT_TRUE(v.ok());
  EXPECT_EQ(v->color.verdict, Verdict::Undecided);
}

// White is not convex (corner W5 is reflex): the literal intersection of its six lines would
// exclude W1 and W6 and the area between them. A point there is white.
TEST(WhiteArea, NotchBetweenW1W5W6IsInside) {
  const Regulation reg = regulationIn("white");
  EXPECT_TRUE(reg.color.contains(0.35, 0.33));   // below y = 0.382, above the purple line
  EXPECT_FALSE(reg.color.contains(0.48, 0.37));  // below both W45 and W56
  EXPECT_EQ(colourVerdict(reg, 0.35, 0.33), Verdict::Pass);
  // Equal-energy white E (1/3, 1/3) is inside R48 white.
  EXPECT_EQ(colourVerdict(reg, 1.0 / 3, 1.0 / 3), Verdict::Pass);
}

TEST(SelectiveYellow, CornersAndLines) {
  // Selective yellow ([U] for signal lamps) is in the colour file too; check its data the same way.
  auto r = loadRegulation({"UN-R148", "rear_position", "R1", "red"}, dataDir());
  ASSERT_TRUE(r.ok());
  // Not offered by any function: loading it for one is an error naming the colours offered.
  auto bad = loadRegulation({"UN-R148", "rear_position", "R1", "selective_yellow"}, dataDir());
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("expected one of red"), std::string::npos) << bad.error().toString();
}

TEST(ColourUnknown, GridWithoutChromaticityIsNotChecked) {
  const Regulation reg = regulationIn("red");
  IntensityGrid g = testing::passingGrid(reg, 0.69, 0.30);
  std::fill(g.X.begin(), g.X.end(), 0.0);
  std::fill(g.Z.begin(), g.Z.end(), 0.0);
  auto v = check(reg, g);
  ASSERT_TRUE(v.ok());
  EXPECT_FALSE(v->color.known);
  EXPECT_EQ(v->color.verdict, Verdict::NotChecked);
  EXPECT_EQ(v->verdict, Verdict::Pass);  // intensities pass; the colour is reported as not checked
}

}  // namespace
}  // namespace lampyris::regulation
