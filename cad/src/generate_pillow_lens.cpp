// The pillow lens generator (docs/design.md, "Pillow lens"): a plate whose inner or outer face is
// tiled with convex pillows. Each pillow's bulge is separable, h(x, y) = f(x) + g(y), in the
// plate's frame (x along right = up × normal, y along up, z along normal). Its slopes are set by
// exact vector refraction (Snell, index `ior`) of light along `normal` so that the far-field
// angles (vertical_polar: H = atan2(r, a), V = asin(u)) are linear in position, reaching ±H/2
// and ±V/2 at the pillow's edges, exactly so on the line across the pillow where the deflection
// is widest (a separable face couples the two: a tilt across changes the deflection along), and
// inside the window everywhere else.
// Each pillow is one exact B-spline face, the tensor product of its two profile curves; the grid
// is centred on the plate and clipped at its edges; the faces, side walls and flat face are sewn
// into a closed, outward-oriented solid.
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <Geom2d_BSplineCurve.hxx>
#include <Geom_BSplineSurface.hxx>
#include <Geom_Curve.hxx>
#include <Precision.hxx>
#include <ShapeFix_Solid.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColgp_Array1OfPnt2d.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shell.hxx>
#include <TopoDS_Solid.hxx>
#include <algorithm>
#include <cmath>
#include <functional>
#include <gp_Pln.hxx>
#include <numbers>
#include <optional>
#include <vector>

#include "generators.h"

namespace lampyris::cad::detail {

namespace {

constexpr double kDegree = std::numbers::pi / 180;
constexpr int kProfileSamples = 9;     // Hermite points (heights, slopes) across one pillow
constexpr int kSimpsonPanels = 64;     // for a profile's height from its slope
constexpr double kSewingTolMm = 1e-5;  // the faces share their boundary curves by construction

Error lensError(const std::string& message) { return makeError("", 0, "pillow lens: " + message); }

// ---- The optics: light along +z through the plate, in the plate's frame ----

// Refraction of unit direction d at a surface of normal `normal` (either side), eta = n_from/n_to;
// nullopt on total internal reflection.
std::optional<Vec3d> refract(const Vec3d& d, const Vec3d& normal, double eta) {
  const Vec3d facing = dot(d, normal) < 0 ? normal : -normal;
  const double cosIn = -dot(d, facing);
  const double sin2Out = eta * eta * (1 - cosIn * cosIn);
  if (sin2Out >= 1) return std::nullopt;
  return normalize(d * eta + facing * (eta * cosIn - std::sqrt(1 - sin2Out)));
}

// The direction leaving the plate where the bulge's slopes are (a, b) = (∂h/∂x, ∂h/∂y). Inner
// face: the pillow (z = −h) refracts air → material, the flat outer face material → air. Outer
// face: the flat inner face passes the light straight, the pillow (z = t + h) material → air.
std::optional<Vec3d> exitDirection(double a, double b, bool inner, double ior) {
  const Vec3d along{0, 0, 1};
  if (inner) {
    const auto inside = refract(along, normalize(Vec3d{a, b, 1}), 1 / ior);
    return inside ? refract(*inside, along, ior) : std::nullopt;
  }
  return refract(along, normalize(Vec3d{-a, -b, 1}), ior);
}

struct FarAngles {
  double h = 0, v = 0;  // radians, vertical_polar about +z
};

std::optional<FarAngles> farAngles(double a, double b, bool inner, double ior) {
  const auto d = exitDirection(a, b, inner, ior);
  if (!d) return std::nullopt;
  return FarAngles{std::atan2(d->x, d->z), std::asin(std::clamp(d->y, -1.0, 1.0))};
}

// Where each axis's deflection is widest across the pillow. A tilt across (b for H, a for V)
// changes the deflection along: out of the material (the outer face) it adds to it, so the
// widest line is the pillow's edge; into the material (the inner face: Snell's sine compresses,
// the flat exit expands again) it takes from it, so the widest line is the middle. Each profile
// is set exactly on its widest line, which keeps every other line inside the window.
struct EdgeSlopes {
  double a = 0, b = 0;  // f' at x = +pitch/2, g' at y = +pitch/2
  bool hWidestAtEdge = false, vWidestAtEdge = false;
  double crossB() const { return hWidestAtEdge ? b : 0; }  // the g' of H's widest line
  double crossA() const { return vWidestAtEdge ? a : 0; }  // the f' of V's widest line
};

// The edge slopes sending the light to (−H/2, −V/2) on the widest lines: Newton's method on
// the exact refraction, from the thin-prism guess a = angle / (n − 1); nullopt if none does.
std::optional<EdgeSlopes> solveEdges(const PillowLensSpec& spec, EdgeSlopes e) {
  const FarAngles target{-spec.spreadDeg.h / 2 * kDegree, -spec.spreadDeg.v / 2 * kDegree};
  e.a = target.h / (spec.ior - 1), e.b = target.v / (spec.ior - 1);
  const auto residual = [&](double a, double b) -> std::optional<FarAngles> {
    EdgeSlopes at = e;
    at.a = a, at.b = b;
    const auto h = farAngles(a, at.crossB(), spec.innerFace, spec.ior);
    const auto v = farAngles(at.crossA(), b, spec.innerFace, spec.ior);
    if (!h || !v) return std::nullopt;
    return FarAngles{h->h - target.h, v->v - target.v};
  };
  for (int iteration = 0; iteration < 100; ++iteration) {
    const auto r = residual(e.a, e.b);
    if (r && std::abs(r->h) < 1e-13 && std::abs(r->v) < 1e-13) return e;
    const double step = 1e-7;
    const auto ra = residual(e.a + step, e.b), rb = residual(e.a, e.b + step);
    if (!r || !ra || !rb) return std::nullopt;
    const double jaa = (ra->h - r->h) / step, jva = (ra->v - r->v) / step;
    const double jab = (rb->h - r->h) / step, jvb = (rb->v - r->v) / step;
    const double det = jaa * jvb - jab * jva;
    if (!(std::abs(det) > 0)) return std::nullopt;
    double da = (jvb * r->h - jab * r->v) / det, db = (jaa * r->v - jva * r->h) / det;
    while (!residual(e.a - da, e.b - db) && std::abs(da) + std::abs(db) > 1e-15) da /= 2, db /= 2;  // clear of TIR
    e.a -= da, e.b -= db;
  }
  return std::nullopt;
}

// Solves the middle lines first, then, where a tilt across widens the deflection, the edges.
Result<EdgeSlopes> edgeSlopes(const PillowLensSpec& spec) {
  auto middle = solveEdges(spec, EdgeSlopes{});
  std::optional<EdgeSlopes> edges;
  if (middle) {
    const auto both = farAngles(middle->a, middle->b, spec.innerFace, spec.ior);
    const auto alongH = farAngles(middle->a, 0, spec.innerFace, spec.ior);
    const auto alongV = farAngles(0, middle->b, spec.innerFace, spec.ior);
    EdgeSlopes widest;
    widest.hWidestAtEdge = both && alongH && std::abs(both->h) > std::abs(alongH->h);
    widest.vWidestAtEdge = both && alongV && std::abs(both->v) > std::abs(alongV->v);
    edges = widest.hWidestAtEdge || widest.vWidestAtEdge ? solveEdges(spec, widest) : middle;
  }
  if (edges) return *edges;
  return lensError("found a spread of " + std::to_string(spec.spreadDeg.h) + " x " + std::to_string(spec.spreadDeg.v) +
                   " degrees, expected one the " + (spec.innerFace ? "inner" : "outer") +
                   " face can refract at index " + std::to_string(spec.ior) +
                   " (no slope gives it: total internal reflection)");
}

// The root in [0, end] of the increasing or decreasing g (g(0) = 0) at `target`, by bisection.
double bisect(const std::function<std::optional<double>(double)>& g, double end, double target) {
  double lo = 0, hi = end;  // g(lo) on target's near side, g(hi) on its far side
  for (int i = 0; i < 200 && lo != hi; ++i) {
    const double mid = (lo + hi) / 2;
    const auto value = g(mid);
    const bool beyond = !value || std::abs(*value) >= std::abs(target);
    (beyond ? hi : lo) = mid;
    if (mid == lo && mid == hi) break;
  }
  return (lo + hi) / 2;
}

// The pillow's two profiles, in its own coordinates (from its centre, |s| ≤ half the pitch).
struct PillowProfiles {
  PillowLensSpec spec;
  EdgeSlopes edge;

  // f'(x): on H's widest line the far H is −H_spread · x / pitch.
  double slopeX(double x) const {
    const double half = spec.pitchHMm / 2, s = std::clamp(std::abs(x), 0.0, half);
    const double target = edge.a == 0 ? 0 : -spec.spreadDeg.h / 2 * kDegree * s / half;
    const auto h = [&](double a) -> std::optional<double> {
      const auto f = farAngles(a, edge.crossB(), spec.innerFace, spec.ior);
      return f ? std::optional(f->h) : std::nullopt;
    };
    const double slope = target == 0 ? 0 : bisect(h, edge.a, target);
    return x < 0 ? -slope : slope;  // f' is odd
  }
  // g'(y): on V's widest line the far V is −V_spread · y / pitch.
  double slopeY(double y) const {
    const double half = spec.pitchVMm / 2, s = std::clamp(std::abs(y), 0.0, half);
    const double target = edge.b == 0 ? 0 : -spec.spreadDeg.v / 2 * kDegree * s / half;
    const auto v = [&](double b) -> std::optional<double> {
      const auto f = farAngles(edge.crossA(), b, spec.innerFace, spec.ior);
      return f ? std::optional(f->v) : std::nullopt;
    };
    const double slope = target == 0 ? 0 : bisect(v, edge.b, target);
    return y < 0 ? -slope : slope;  // g' is odd
  }
};

// A profile's height at s, zero at the pillow's edge ±half: ∫ from |s| to half of −slope (Simpson).
double heightAt(const std::function<double(double)>& slope, double s, double half) {
  const double from = std::min(std::abs(s), half), width = (half - from) / kSimpsonPanels;
  double sum = 0;
  for (int i = 0; i <= kSimpsonPanels; ++i) {
    const double weight = (i == 0 || i == kSimpsonPanels) ? 1 : (i % 2 ? 4 : 2);
    sum += weight * -slope(from + i * width);
  }
  return sum * width / 3;
}

// ---- The geometry ----

// One pillow's extent along an axis of the plate (plate coordinates, mm), clipped to the plate.
struct Cell {
  double from = 0, to = 0, centre = 0;
};

// A grid of pitch `pitch` centred on the plate; a near-whole number of pitches counts as whole.
std::vector<Cell> cellsAcross(double size, double pitch) {
  const double count = size / pitch;
  const int n = std::max(1, int(std::abs(count - std::round(count)) < 1e-6 ? std::round(count) : std::ceil(count)));
  std::vector<Cell> cells;
  for (int i = 0; i < n; ++i) {
    const double lo = -n * pitch / 2 + i * pitch;
    cells.push_back({i == 0 ? -size / 2 : lo, i == n - 1 ? size / 2 : lo + pitch, lo + pitch / 2});
  }
  return cells;
}

// The profile curve (plate coordinate, height) over one cell: the cubic Hermite spline of the
// heights and slopes at kProfileSamples points, as a B-spline (double inner knots: C1). Its
// parameter is the plate coordinate itself (the poles' first coordinates make x(u) = u).
Handle(Geom2d_BSplineCurve)
    profileCurve(const Cell& cell, const std::function<double(double)>& slope, double halfPitch) {
  constexpr int segments = kProfileSamples - 1;
  const double step = (cell.to - cell.from) / segments;
  TColgp_Array1OfPnt2d poles(1, 2 * segments + 2);
  TColStd_Array1OfReal knots(1, segments + 1);
  TColStd_Array1OfInteger multiplicities(1, segments + 1);
  for (int k = 0; k <= segments; ++k) {
    const double u = k == segments ? cell.to : cell.from + k * step, s = u - cell.centre;
    const gp_Pnt2d point(u, heightAt(slope, s, halfPitch));
    const gp_Vec2d third = gp_Vec2d(1, slope(s)) * (step / 3);       // Bézier handles of the segments
    if (k > 0) poles.SetValue(2 * k + 1, point.Translated(-third));  // poles: P0, P0+, P1−, P1+, ...
    if (k < segments) poles.SetValue(2 * k + 2, point.Translated(third));
    if (k == 0) poles.SetValue(1, point);
    if (k == segments) poles.SetValue(2 * segments + 2, point);
    knots.SetValue(k + 1, u);
    multiplicities.SetValue(k + 1, k == 0 || k == segments ? 4 : 2);
  }
  return new Geom2d_BSplineCurve(poles, knots, multiplicities, 3);
}

// The plate's frame: local (x, y, z) along right, up, normal from the inner face's centre.
struct Frame {
  Vec3d origin, right, up, normal;
  gp_Pnt at(double x, double y, double z) const {
    const Vec3d p = origin + right * x + up * y + normal * z;
    return {p.x, p.y, p.z};
  }
};

// The pillow's face z = base + side · (f(x) + g(y)): the tensor product of the two profile
// curves' B-spline bases, whose partition of unity makes it exactly the separable surface.
Handle(Geom_BSplineSurface) pillowSurface(const Frame& frame, double base, double side, const Geom2d_BSplineCurve& fx,
                                          const Geom2d_BSplineCurve& gy) {
  TColgp_Array2OfPnt poles(1, fx.NbPoles(), 1, gy.NbPoles());
  for (int i = 1; i <= fx.NbPoles(); ++i)
    for (int j = 1; j <= gy.NbPoles(); ++j) {
      const gp_Pnt2d p = fx.Pole(i), q = gy.Pole(j);
      poles.SetValue(i, j, frame.at(p.X(), q.X(), base + side * (p.Y() + q.Y())));
    }
  return new Geom_BSplineSurface(poles, fx.Knots(), gy.Knots(), fx.Multiplicities(), gy.Multiplicities(), fx.Degree(),
                                 gy.Degree());
}

// A side wall in `plane`: the chain of pillow boundary curves (in order), then straight back to
// the flat face through flatEnd and flatStart.
TopoDS_Face wallFace(const std::vector<Handle(Geom_Curve)>& chain, const gp_Pnt& flatStart, const gp_Pnt& flatEnd,
                     const gp_Pln& plane) {
  BRepBuilderAPI_MakeWire wire;
  for (const auto& curve : chain) wire.Add(BRepBuilderAPI_MakeEdge(curve).Edge());
  const gp_Pnt chainStart = chain.front()->Value(chain.front()->FirstParameter());
  const gp_Pnt chainEnd = chain.back()->Value(chain.back()->LastParameter());
  wire.Add(BRepBuilderAPI_MakeEdge(chainEnd, flatEnd).Edge());
  wire.Add(BRepBuilderAPI_MakeEdge(flatEnd, flatStart).Edge());
  wire.Add(BRepBuilderAPI_MakeEdge(flatStart, chainStart).Edge());
  if (!wire.IsDone()) throw Standard_Failure("pillow lens side wall: its edges do not join");
  BRepBuilderAPI_MakeFace face(plane, wire.Wire(), Standard_True);
  if (!face.IsDone()) throw Standard_Failure("pillow lens side wall: no face");
  return face.Face();
}

struct Grid {
  std::vector<Cell> columns, rows;
  std::vector<std::vector<Handle(Geom_BSplineSurface)>> pillows;  // [column][row]
};

// The pillow surfaces, column by column; full cells of one axis share one profile curve shape.
Grid pillowGrid(const PillowLensSpec& spec, const PillowProfiles& profiles, const Frame& frame) {
  Grid grid{cellsAcross(spec.widthMm, spec.pitchHMm), cellsAcross(spec.heightMm, spec.pitchVMm), {}};
  const double base = spec.innerFace ? 0 : spec.thicknessMm, side = spec.innerFace ? -1 : 1;
  std::vector<Handle(Geom2d_BSplineCurve)> rowCurves;
  for (const Cell& row : grid.rows)
    rowCurves.push_back(profileCurve(
        row, [&](double s) { return profiles.slopeY(s); }, spec.pitchVMm / 2));
  for (const Cell& column : grid.columns) {
    const auto fx = profileCurve(
        column, [&](double s) { return profiles.slopeX(s); }, spec.pitchHMm / 2);
    grid.pillows.emplace_back();
    for (const auto& gy : rowCurves) grid.pillows.back().push_back(pillowSurface(frame, base, side, *fx, *gy));
  }
  return grid;
}

// The four side walls, each from the pillows' boundary curves along its side of the plate.
std::vector<TopoDS_Face> sideWalls(const PillowLensSpec& spec, const Grid& grid, const Frame& frame) {
  const double flat = spec.innerFace ? spec.thicknessMm : 0, w = spec.widthMm / 2, h = spec.heightMm / 2;
  const auto chain = [&](bool alongRows, bool last) {
    std::vector<Handle(Geom_Curve)> curves;
    const size_t n = alongRows ? grid.rows.size() : grid.columns.size();
    for (size_t k = 0; k < n; ++k) {
      const auto& s = alongRows ? grid.pillows[last ? grid.columns.size() - 1 : 0][k]
                                : grid.pillows[k][last ? grid.rows.size() - 1 : 0];
      double u1, u2, v1, v2;
      s->Bounds(u1, u2, v1, v2);
      curves.push_back(alongRows ? s->UIso(last ? u2 : u1) : s->VIso(last ? v2 : v1));
    }
    return curves;
  };
  const auto plane = [&](const Vec3d& point, const Vec3d& n) {
    const gp_Pnt p = frame.at(point.x, point.y, point.z);
    return gp_Pln(p, gp_Dir(n.x, n.y, n.z));
  };
  return {wallFace(chain(true, false), frame.at(-w, -h, flat), frame.at(-w, h, flat), plane({-w, 0, 0}, frame.right)),
          wallFace(chain(true, true), frame.at(w, -h, flat), frame.at(w, h, flat), plane({w, 0, 0}, frame.right)),
          wallFace(chain(false, false), frame.at(-w, -h, flat), frame.at(w, -h, flat), plane({0, -h, 0}, frame.up)),
          wallFace(chain(false, true), frame.at(-w, h, flat), frame.at(w, h, flat), plane({0, h, 0}, frame.up))};
}

TopoDS_Face flatFace(const PillowLensSpec& spec, const Frame& frame) {
  const double flat = spec.innerFace ? spec.thicknessMm : 0, w = spec.widthMm / 2, h = spec.heightMm / 2;
  BRepBuilderAPI_MakePolygon polygon(frame.at(-w, -h, flat), frame.at(w, -h, flat), frame.at(w, h, flat),
                                     frame.at(-w, h, flat), Standard_True);
  return BRepBuilderAPI_MakeFace(polygon.Wire(), Standard_True).Face();
}

// Sews the faces into one shell and makes it an outward-oriented solid.
Result<TopoDS_Shape> sewSolid(const std::vector<TopoDS_Face>& faces) {
  BRepBuilderAPI_Sewing sewing(kSewingTolMm);
  for (const auto& face : faces) sewing.Add(face);
  sewing.Perform();
  const TopoDS_Shape sewn = sewing.SewedShape();
  if (sewn.ShapeType() != TopAbs_SHELL || sewing.NbFreeEdges() != 0)
    return lensError("found " + std::to_string(sewing.NbFreeEdges()) +
                     " free edges after sewing, expected one closed shell");
  ShapeFix_Solid fix;
  const TopoDS_Solid solid = fix.SolidFromShell(TopoDS::Shell(sewn));
  if (solid.IsNull()) return lensError("found a shell that makes no solid, expected a closed solid");
  return TopoDS_Shape(solid);
}

}  // namespace

Result<TopoDS_Shape> makePillowLens(const PillowLensSpec& spec) {
  LAMPYRIS_ASSIGN_OR_RETURN(const EdgeSlopes edge, edgeSlopes(spec));
  const PillowProfiles profiles{spec, edge};
  const Frame frame{spec.center, cross(spec.up, spec.normal), spec.up, spec.normal};
  const Grid grid = pillowGrid(spec, profiles, frame);
  std::vector<TopoDS_Face> faces;
  for (const auto& column : grid.pillows)
    for (const auto& surface : column) {
      BRepBuilderAPI_MakeFace face(surface, Precision::Confusion());
      if (!face.IsDone()) return lensError("found a pillow surface that makes no face");
      faces.push_back(face.Face());
    }
  for (const auto& wall : sideWalls(spec, grid, frame)) faces.push_back(wall);
  faces.push_back(flatFace(spec, frame));
  return sewSolid(faces);
}

}  // namespace lampyris::cad::detail
