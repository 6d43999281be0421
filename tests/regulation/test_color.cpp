// Acceptance 2: chromaticities just inside and just outside every boundary line of red, amber
// and white (and selective yellow), through the checker; and the typed boundary data against
// the printed corner points and the spectral locus of the embedded CIE table.
#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <tuple>

#include "grid_maker.h"
#include "lampyris/core/cie.h"
#include "lampyris/core/text.h"
#include "lampyris/regulation/checker.h"

namespace lampyris::regulation {
namespace {

namespace fs = std::filesystem;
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

// Selective yellow is offered by no function, so the checker cannot load it from the data
// folder as it stands: one offering it is made here, a copy of data/regulations whose rear fog
// lamp F1 asks for selective_yellow (the colour file itself copied unchanged).
Regulation selectiveYellow(const fs::path& dir) {
  fs::create_directories(dir);
  for (const auto& e : fs::directory_iterator(dataDir()))
    fs::copy_file(e.path(), dir / e.path().filename(), fs::copy_options::overwrite_existing);
  auto text = readWholeFile((dir / "un-r148_rear_fog.yaml").string());
  EXPECT_TRUE(text.ok());
  std::string s = text.ok() ? *text : "";
  const std::string red = "{category: F1, colours: [red]";
  const size_t at = s.find(red);
  EXPECT_NE(at, std::string::npos);
  if (at != std::string::npos) s.replace(at, red.size(), "{category: F1, colours: [selective_yellow]");
  EXPECT_TRUE(writeFileAtomically((dir / "un-r148_rear_fog.yaml").string(), s).ok());
  auto r = loadRegulation({"UN-R148", "rear_fog", "F1", "selective_yellow"}, dir.string());
  EXPECT_TRUE(r.ok()) << r.error().toString();
  return r.ok() ? *r : Regulation{};
}

// The limits as cited (UN R48 §2.29 as printed in the EU OJ copy; data/regulations/SOURCES.md
// section 4.1), typed here from the citation, not read from the data: a·x + b·y ≥ c inside
// (senses read from the corner points), and the corners SY1 … SY5.
struct CitedLine {
  const char* name;
  double a, b, c;
};
constexpr CitedLine kSyLines[] = {{"SY12 green", 1.290, -1, 0.100},  // y ≤ 1.290x − 0.100
                                  {"SY34 red", -0.580, 1, 0.138},    // y ≥ 0.138 + 0.580x
                                  {"SY45 yellowish white", 0, 1, 0.440},
                                  {"SY51 white", 1, 1, 0.940}};
constexpr double kSyCorners[][2] = {{0.454, 0.486}, {0.480, 0.519}, {0.545, 0.454}, {0.521, 0.440}, {0.500, 0.440}};
// Each corner's lines (index into kSyLines; −1: the spectral locus, not tested).
constexpr int kSyCornerLines[][2] = {{3, 0}, {0, -1}, {-1, 1}, {1, 2}, {2, 3}};

// The unit normal of a cited line pointing inside, and the signed distance of (x, y), inside > 0.
void inward(const CitedLine& l, double& nx, double& ny) {
  const double n = std::hypot(l.a, l.b);
  nx = l.a / n;
  ny = l.b / n;
}
double citedDistance(const CitedLine& l, double x, double y) {
  return (l.a * x + l.b * y - l.c) / std::hypot(l.a, l.b);
}
struct Vec2 {
  double x, y;
};

// Corner k of the cited limits: the intersection of its two cited lines (or, on the spectral
// locus, the printed corner moved onto its one line); `expect(x, y, inside, what)` is called
// for the point at distance `delta` inside its line(s), and, for each line, for the point
// `delta` outside that line and still `delta` inside the other (moved along the other line).
template <typename Expect>
void corner(size_t k, double delta, const Expect& expect) {
  const std::string name = "SY" + std::to_string(k + 1);
  const int i = kSyCornerLines[k][0] >= 0 ? kSyCornerLines[k][0] : kSyCornerLines[k][1];
  const int j = kSyCornerLines[k][0] >= 0 ? kSyCornerLines[k][1] : -1;
  const CitedLine& li = kSyLines[i];
  double nix, niy;
  inward(li, nix, niy);
  if (j < 0) {
    const double d = citedDistance(li, kSyCorners[k][0], kSyCorners[k][1]);
    const double px = kSyCorners[k][0] - d * nix, py = kSyCorners[k][1] - d * niy;
    expect(px + delta * nix, py + delta * niy, true, name + ", just inside");
    expect(px - delta * nix, py - delta * niy, false, name + ", just outside " + li.name);
    return;
  }
  const CitedLine& lj = kSyLines[j];
  double njx, njy;
  inward(lj, njx, njy);
  const double det = li.a * lj.b - lj.a * li.b;
  const double px = (li.c * lj.b - lj.c * li.b) / det, py = (li.a * lj.c - lj.a * li.c) / det;
  const double cosAngle = nix * njx + niy * njy, k1 = delta / (1 + cosAngle);
  const double inX = px + k1 * (nix + njx), inY = py + k1 * (niy + njy);  // delta inside both
  expect(inX, inY, true, name + ", just inside");
  for (const auto& [n, t, line] :
       {std::tuple{Vec2{nix, niy}, Vec2{-njy, njx}, li.name}, std::tuple{Vec2{njx, njy}, Vec2{-niy, nix}, lj.name}}) {
    const double along = n.x * t.x + n.y * t.y;  // the other line's direction, against this one's normal
    const double s = -2 * delta / along;
    expect(inX + s * t.x, inY + s * t.y, false, name + ", just outside " + line);
  }
}

// The loaded region against the citation, through the checker's verdict as well as contains():
// 0.001 inside each cited line at the middle of its edge passes, 0.001 outside fails (a line
// moved or turned by more than the printed precision fails one of them); and at each corner the
// same 0.001 inside both its lines passes, and 0.001 outside either fails. The corners printed
// to 3 decimals lie within 6e-4 of their lines (a check of the citation itself).
TEST(SelectiveYellow, CornersAndLinesAgreeWithTheCitedLimits) {
  // Not offered by any function of the data folder: loading it for one is an error naming the
  // colours offered.
  auto bad = loadRegulation({"UN-R148", "rear_position", "R1", "selective_yellow"}, dataDir());
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("expected one of red"), std::string::npos) << bad.error().toString();
  const fs::path dir = fs::temp_directory_path() / ("lampyris_selective_yellow_" + std::to_string(::getpid()));
  const Regulation reg = selectiveYellow(dir);
  fs::remove_all(dir);
  ASSERT_FALSE(reg.color.empty());
  EXPECT_EQ(reg.color.status, "U") << "which white limit applies to signal lamps is not confirmed";
  ASSERT_EQ(reg.color.corners.size(), std::size(kSyCorners));
  for (size_t k = 0; k < std::size(kSyCorners); ++k) {
    EXPECT_NEAR(reg.color.corners[k].first, kSyCorners[k][0], 1e-12) << "SY" << k + 1;
    EXPECT_NEAR(reg.color.corners[k].second, kSyCorners[k][1], 1e-12) << "SY" << k + 1;
  }
  const double delta = 1e-3;
  auto expectSide = [&](double x, double y, bool inside, const std::string& what) {
    SCOPED_TRACE(what + " at (" + std::to_string(x) + ", " + std::to_string(y) + ")");
    EXPECT_EQ(reg.color.contains(x, y), inside);
    EXPECT_EQ(toString(colourVerdict(reg, x, y)), toString(inside ? Verdict::Pass : Verdict::Fail));
  };
  for (size_t i = 0; i < std::size(kSyLines); ++i) {
    const CitedLine& l = kSyLines[i];
    std::vector<size_t> ends;  // the corners on this line
    for (size_t k = 0; k < std::size(kSyCorners); ++k)
      if (kSyCornerLines[k][0] == int(i) || kSyCornerLines[k][1] == int(i)) {
        EXPECT_LT(std::abs(citedDistance(l, kSyCorners[k][0], kSyCorners[k][1])), 6e-4)
            << "SY" << k + 1 << " " << l.name;
        ends.push_back(k);
      }
    ASSERT_EQ(ends.size(), 2u) << l.name;
    double nx, ny;
    inward(l, nx, ny);
    double mx = (kSyCorners[ends[0]][0] + kSyCorners[ends[1]][0]) / 2,
           my = (kSyCorners[ends[0]][1] + kSyCorners[ends[1]][1]) / 2;
    const double d = citedDistance(l, mx, my);
    mx -= d * nx;  // onto the cited line
    my -= d * ny;
    expectSide(mx + delta * nx, my + delta * ny, true, std::string(l.name) + ", just inside");
    expectSide(mx - delta * nx, my - delta * ny, false, std::string(l.name) + ", just outside");
  }
  for (size_t k = 0; k < std::size(kSyCorners); ++k) corner(k, delta, expectSide);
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
