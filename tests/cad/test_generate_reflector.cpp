// generate: reflector (issue 29): the faceted reflector is one valid shell facing its focus,
// and every facet reflects a ray from the focus into its own spread window about its aim. The
// independent answer is the law of reflection applied to the tessellated part's exact normals,
// compared with the window the spec asks for (and with the designed direction at each point).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

#include "lampyris/cad/generate.h"

namespace lampyris::cad {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

struct Frame {
  Vec3d focus, right, up, axis;
};
Frame frameOf(const ReflectorSpec& s) { return {s.focus, cross(s.up, s.axis), s.up, s.axis}; }

// vertical_polar angles (degrees) of a direction in the source frame.
AnglePair anglesOf(const Frame& f, const Vec3d& d) {
  return {std::atan2(dot(d, f.right), dot(d, f.axis)) / kDeg, std::asin(std::clamp(dot(d, f.up), -1.0, 1.0)) / kDeg};
}

ReflectorSpec squareCup() {
  ReflectorSpec s;
  s.focus = {5, -3, 2};
  s.axis = {0, -1, 0};  // a frame that is not the scene's, so the placement is tested too
  s.up = {0, 0, 1};
  s.focalMm = 8;
  s.apertureWidthMm = s.apertureHeightMm = 60;
  s.columns = s.rows = 4;
  s.spreadDeg = {{20, 8}};
  s.aimDeg = {{0, 0}};
  return s;
}

Result<Part> build(const ReflectorSpec& spec) {
  GeneratedPartSpec part;
  part.name = "Cup";
  part.spec = spec;
  return tessellateGenerated(part, TessellationSettings{0.005, 5});
}

// What the facets of a part do with rays from the focus, measured against the spec's windows.
struct FacetSurvey {
  int facets = 0, walls = 0;
  std::set<int> cellsSeen;
  double worstOutside = 0;        // degrees beyond the facet's window (0: all inside)
  double worstFromDesign = 0;     // degrees between reflected and designed direction
  double worstEdgeShortfall = 0;  // degrees by which the facet's extreme H, V miss the window's edges
  double worstFacingBack = 1;     // the smallest cos between normal and the way to the focus
  double largestRadius = 0;       // mm from the axis, over every vertex
};

FacetSurvey survey(const Part& part, const ReflectorSpec& spec) {
  const Frame f = frameOf(spec);
  const bool round = spec.apertureRadiusMm > 0;
  const double width = round ? 2 * spec.apertureRadiusMm : spec.apertureWidthMm;
  const double height = round ? 2 * spec.apertureRadiusMm : spec.apertureHeightMm;
  FacetSurvey out;
  for (const Vec3d& p : part.positions) {
    const Vec3d q = p - f.focus;
    out.largestRadius = std::max(out.largestRadius, std::hypot(dot(q, f.right), dot(q, f.up)));
  }
  for (const Face& face : part.faces) {
    std::set<uint32_t> verts;
    for (uint32_t t = face.firstTriangle; t < face.firstTriangle + face.triangleCount; ++t)
      for (uint32_t v : part.triangles[t]) verts.insert(v);
    Vec3d centre{0, 0, 0};
    double axial = 0;
    for (uint32_t v : verts) {
      centre += part.positions[v] / double(verts.size());
      axial += std::abs(dot(part.normals[v], f.axis)) / double(verts.size());
    }
    if (axial < 0.1) {  // a wall: parallel to the axis
      ++out.walls;
      continue;
    }
    ++out.facets;
    const double cx = dot(centre - f.focus, f.right), cy = dot(centre - f.focus, f.up);
    const int column = int(std::floor((cx + width / 2) / (width / spec.columns)));
    const int row = int(std::floor((height / 2 - cy) / (height / spec.rows)));
    const int index = row * spec.columns + column;
    out.cellsSeen.insert(index);
    const AnglePair spread = spec.spreadDeg.size() == 1 ? spec.spreadDeg[0] : spec.spreadDeg[size_t(index)];
    const AnglePair aim = spec.aimDeg.size() == 1 ? spec.aimDeg[0] : spec.aimDeg[size_t(index)];
    const double x0 = -width / 2 + width * column / spec.columns, x1 = x0 + width / spec.columns;
    const double y1 = height / 2 - height * row / spec.rows, y0 = y1 - height / spec.rows;
    AnglePair lo{1e9, 1e9}, hi{-1e9, -1e9};
    for (uint32_t v : verts) {
      const Vec3d& p = part.positions[v];
      const Vec3d& n = part.normals[v];
      const Vec3d in = normalize(p - f.focus);
      out.worstFacingBack = std::min(out.worstFacingBack, dot(n, in * -1.0));
      const Vec3d outDir = in - n * (2 * dot(in, n));
      const AnglePair a = anglesOf(f, outDir);
      lo = {std::min(lo.h, a.h), std::min(lo.v, a.v)};
      hi = {std::max(hi.h, a.h), std::max(hi.v, a.v)};
      out.worstOutside =
          std::max({out.worstOutside, std::abs(a.h - aim.h) - spread.h / 2, std::abs(a.v - aim.v) - spread.v / 2});
      // The designed direction at this point's cell coordinates (the uncrossed facet).
      const double s = (2 * dot(p - f.focus, f.right) - (x0 + x1)) / (x1 - x0);
      const double t = (2 * dot(p - f.focus, f.up) - (y0 + y1)) / (y1 - y0);
      const double h = (aim.h + s * spread.h / 2) * kDeg, vv = (aim.v + t * spread.v / 2) * kDeg;
      const Vec3d design =
          f.right * (std::cos(vv) * std::sin(h)) + f.up * std::sin(vv) + f.axis * (std::cos(vv) * std::cos(h));
      out.worstFromDesign = std::max(out.worstFromDesign, std::acos(std::clamp(dot(design, outDir), -1.0, 1.0)) / kDeg);
    }
    if (!round)  // a clipped facet need not reach its window's edges
      out.worstEdgeShortfall =
          std::max({out.worstEdgeShortfall, lo.h - (aim.h - spread.h / 2), (aim.h + spread.h / 2) - hi.h,
                    lo.v - (aim.v - spread.v / 2), (aim.v + spread.v / 2) - hi.v});
  }
  return out;
}

// A facet's designed normal field is close to, not exactly, a gradient (the mapping of a
// rectangle of cell coordinates onto a rectangle of angles is twisted by the oblique incidence
// on the diagonal facets), so the generator builds the least-squares surface of its slopes and
// fits a B-spline to it. Measured on these specs: the reflected rays leave their window by at
// most 0.22° (at facet corners) and differ from the designed direction at their own cell
// coordinates by at most 0.81° (the twist). The tolerances below hold those with a margin; both
// are under the 0.54° half-angle a 0.3 mm die subtends 16 mm away (the cup of the optics test).
constexpr double kWindowToleranceDeg = 0.3;
constexpr double kDesignToleranceDeg = 1.0;

TEST(Reflector, EveryFacetSendsTheFocusIntoItsSpreadWindow) {
  const ReflectorSpec spec = squareCup();
  auto part = build(spec);
  ASSERT_TRUE(part.ok()) << part.error().toString();
  // One sewn shell: no edge shared by three faces, all faces wound alike.
  EXPECT_EQ(part->checks.nonManifoldEdges, 0);
  EXPECT_EQ(part->checks.inconsistentlyOriented, 0);
  const FacetSurvey s = survey(*part, spec);
  EXPECT_EQ(s.facets, 16);
  EXPECT_EQ(s.cellsSeen.size(), 16u);
  EXPECT_GT(s.walls, 0);
  EXPECT_EQ(size_t(s.facets + s.walls), part->faces.size());
  EXPECT_GT(s.worstFacingBack, 0) << "a facet faces away from the focus";
  EXPECT_LT(s.worstOutside, kWindowToleranceDeg);
  EXPECT_LT(s.worstFromDesign, kDesignToleranceDeg);
  EXPECT_LT(s.worstEdgeShortfall, kWindowToleranceDeg) << "a facet does not fill its spread";
  std::printf("square cup: outside %.4f deg, from design %.4f deg, edge shortfall %.4f deg, %d walls\n", s.worstOutside,
              s.worstFromDesign, s.worstEdgeShortfall, s.walls);
}

TEST(Reflector, FacetsWithTheirOwnAimsAndSpreadsMoveTheirWindows) {
  ReflectorSpec spec = squareCup();
  spec.axis = {0, 0, 1};
  spec.up = {0, 1, 0};
  spec.apertureWidthMm = 40;
  spec.apertureHeightMm = 30;
  spec.columns = 3;
  spec.rows = 2;
  spec.spreadDeg = {{10, 6}, {16, 4}, {10, 6}, {12, 8}, {20, 6}, {6, 6}};
  spec.aimDeg = {{5, -5}, {0, 3}, {-6, 0}, {8, 2}, {-3, -4}, {0, 0}};
  auto part = build(spec);
  ASSERT_TRUE(part.ok()) << part.error().toString();
  const FacetSurvey s = survey(*part, spec);
  EXPECT_EQ(s.facets, 6);
  EXPECT_EQ(s.cellsSeen.size(), 6u);
  EXPECT_GT(s.worstFacingBack, 0);
  EXPECT_LT(s.worstOutside, kWindowToleranceDeg);
  EXPECT_LT(s.worstFromDesign, kDesignToleranceDeg);
  EXPECT_LT(s.worstEdgeShortfall, kWindowToleranceDeg);
  std::printf("aimed cup: outside %.4f deg, from design %.4f deg, edge shortfall %.4f deg, %d walls\n", s.worstOutside,
              s.worstFromDesign, s.worstEdgeShortfall, s.walls);
}

TEST(Reflector, ARoundApertureClipsTheGridToTheDisk) {
  ReflectorSpec spec = squareCup();
  spec.apertureWidthMm = spec.apertureHeightMm = 0;
  spec.apertureRadiusMm = 25;
  auto part = build(spec);
  ASSERT_TRUE(part.ok()) << part.error().toString();
  EXPECT_EQ(part->checks.nonManifoldEdges, 0);
  EXPECT_EQ(part->checks.inconsistentlyOriented, 0);
  const FacetSurvey s = survey(*part, spec);
  EXPECT_EQ(s.facets, 16);  // every cell of the 4 x 4 grid meets the disk
  EXPECT_NEAR(s.largestRadius, 25, 1e-3);
  EXPECT_GT(s.worstFacingBack, 0);
  EXPECT_LT(s.worstOutside, kWindowToleranceDeg);
  EXPECT_LT(s.worstFromDesign, kDesignToleranceDeg);
  std::printf("round cup: outside %.4f deg, from design %.4f deg, %d walls\n", s.worstOutside, s.worstFromDesign,
              s.walls);
  // A finer grid leaves out the cells wholly outside the disk: of 8 x 8 cells of 6.25 mm, the
  // corner ones lie beyond radius 25 (nearest corner at 18.75·√2 = 26.5 mm; the next ones in
  // reach 22.5 mm).
  spec.columns = spec.rows = 8;
  auto fine = build(spec);
  ASSERT_TRUE(fine.ok()) << fine.error().toString();
  EXPECT_EQ(survey(*fine, spec).facets, 64 - 4);
}

TEST(Reflector, ASingleFacetIsAShellOfOneFace) {
  ReflectorSpec spec = squareCup();
  spec.columns = spec.rows = 1;
  spec.apertureWidthMm = spec.apertureHeightMm = 24;
  spec.spreadDeg = {{12, 6}};
  spec.aimDeg = {{-3, 2}};
  auto part = build(spec);
  ASSERT_TRUE(part.ok()) << part.error().toString();
  const FacetSurvey s = survey(*part, spec);
  EXPECT_EQ(s.facets, 1);
  EXPECT_EQ(s.walls, 0);
  EXPECT_GT(s.worstFacingBack, 0);
  EXPECT_LT(s.worstOutside, kWindowToleranceDeg);
  EXPECT_LT(s.worstEdgeShortfall, kWindowToleranceDeg);
}

TEST(Reflector, BadSpecsAreRefusedWithTheirReason) {
  ReflectorSpec noFocal = squareCup();
  noFocal.focalMm = 0;
  auto a = build(noFocal);
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.error().toString().find("focal"), std::string::npos) << a.error().toString();
  ReflectorSpec wrongCount = squareCup();
  wrongCount.spreadDeg = {{20, 8}, {20, 8}};
  auto b = build(wrongCount);
  ASSERT_FALSE(b.ok());
  EXPECT_NE(b.error().toString().find("spread"), std::string::npos) << b.error().toString();
  // Aimed 80° up, the upper facets would need a normal turned back across the axis.
  ReflectorSpec steep = squareCup();
  steep.aimDeg = {{0, 80}};
  auto c = build(steep);
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.error().toString().find("cannot reflect"), std::string::npos) << c.error().toString();
}

}  // namespace
}  // namespace lampyris::cad
