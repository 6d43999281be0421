// The faceted reflector as a B-rep (docs/design.md, "Faceted reflector"): every facet a B-spline
// height field over its cell fitted to the heights of reflector_facets.h, walls (ruled faces)
// closing the steps between neighbouring facets, all sewn into one shell that faces the focus,
// clipped to the disk for a round aperture, then placed in the source's frame.
#include <BRepAdaptor_Surface.hxx>
#include <BRepAlgoAPI_Common.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRepBuilderAPI_Transform.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRep_Builder.hxx>
#include <GeomAPI_PointsToBSplineSurface.hxx>
#include <GeomFill.hxx>
#include <Geom_BSplineSurface.hxx>
#include <Precision.hxx>
#include <TColStd_Array2OfReal.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Shell.hxx>
#include <algorithm>
#include <map>
#include <optional>

#include "generators.h"
#include "reflector_facets.h"

namespace lampyris::cad::detail {

namespace {

constexpr int kGridPoints = 17;           // heights per facet along each direction (odd)
constexpr double kFitToleranceMm = 1e-6;  // largest distance of the B-spline from the heights
constexpr double kSewToleranceMm = 1e-4;  // facet edges closer than this are one edge, no wall

struct Facet {
  FacetCell cell;
  Handle(Geom_BSplineSurface) surface;  // local frame: S(u, v) = (u, v, z(u, v))
  double zLo = 0, zHi = 0;              // the range of its heights
};

Result<Facet> buildFacet(const FacetCell& cell, double focalMm) {
  LAMPYRIS_ASSIGN_OR_RETURN(const FacetHeights heights, integrateFacet(cell, focalMm, kGridPoints));
  TColStd_Array2OfReal z(1, kGridPoints, 1, kGridPoints);
  for (int i = 0; i < kGridPoints; ++i)
    for (int j = 0; j < kGridPoints; ++j) z(i + 1, j + 1) = heights.at(i, j);
  const double dx = (cell.x1 - cell.x0) / (kGridPoints - 1), dy = (cell.y1 - cell.y0) / (kGridPoints - 1);
  GeomAPI_PointsToBSplineSurface fit(z, cell.x0, dx, cell.y0, dy, 3, 8, GeomAbs_C2, kFitToleranceMm);
  if (!fit.IsDone()) return makeError("", 0, "found a facet the B-spline fit failed on, expected a fitted surface");
  const auto [lo, hi] = std::minmax_element(heights.z.begin(), heights.z.end());
  return Facet{cell, fit.Surface(), *lo, *hi};
}

// The facet's edge curve on the side it shares with its neighbour: the iso-line x = const
// (acrossX: a neighbour to the right) or y = const (a neighbour below), over [first, last].
struct EdgeCurve {
  Handle(Geom_Curve) curve;
  double first = 0, last = 0;
};
EdgeCurve sharedEdge(const Facet& f, bool acrossX, double at) {
  if (acrossX) return {f.surface->UIso(at), f.cell.y0, f.cell.y1};
  return {f.surface->VIso(at), f.cell.x0, f.cell.x1};
}

// The ruled wall between facet a and its neighbour b (to the right when acrossX, else below),
// nothing where their edges coincide within the sewing tolerance.
std::optional<TopoDS_Face> wallBetween(const Facet& a, const Facet& b, bool acrossX) {
  const double at = acrossX ? a.cell.x1 : a.cell.y0;
  const EdgeCurve ea = sharedEdge(a, acrossX, at), eb = sharedEdge(b, acrossX, at);
  double gap = 0;
  for (int k = 0; k <= 16; ++k) {
    const double p = ea.first + (ea.last - ea.first) * k / 16;
    gap = std::max(gap, ea.curve->Value(p).Distance(eb.curve->Value(p)));
  }
  if (gap < kSewToleranceMm) return std::nullopt;
  const Handle(Geom_Surface) ruled = GeomFill::Surface(ea.curve, eb.curve);
  double u0 = 0, u1 = 0, v0 = 0, v1 = 0;
  ruled->Bounds(u0, u1, v0, v1);
  return BRepBuilderAPI_MakeFace(ruled, u0, u1, v0, v1, Precision::Confusion()).Face();
}

// Facets and the walls between every pair of neighbours, as loose faces.
std::vector<TopoDS_Face> facetsAndWalls(const std::vector<Facet>& facets) {
  std::map<std::pair<int, int>, const Facet*> byCell;
  for (const Facet& f : facets) byCell[{f.cell.row, f.cell.column}] = &f;
  std::vector<TopoDS_Face> faces;
  for (const Facet& f : facets)
    faces.push_back(
        BRepBuilderAPI_MakeFace(f.surface, f.cell.x0, f.cell.x1, f.cell.y0, f.cell.y1, Precision::Confusion()));
  for (const Facet& f : facets) {
    const auto right = byCell.find({f.cell.row, f.cell.column + 1});
    const auto below = byCell.find({f.cell.row + 1, f.cell.column});
    if (right != byCell.end())
      if (auto wall = wallBetween(f, *right->second, true)) faces.push_back(*wall);
    if (below != byCell.end())
      if (auto wall = wallBetween(f, *below->second, false)) faces.push_back(*wall);
  }
  return faces;
}

// The one shell in `shape` (a lone face becomes a shell of one face).
Result<TopoDS_Shell> onlyShell(const TopoDS_Shape& shape) {
  std::vector<TopoDS_Shell> shells;
  for (TopExp_Explorer e(shape, TopAbs_SHELL); e.More(); e.Next()) shells.push_back(TopoDS::Shell(e.Current()));
  if (shells.size() == 1) return shells[0];
  int faces = 0;
  TopoDS_Shape lone;
  for (TopExp_Explorer e(shape, TopAbs_FACE, TopAbs_SHELL); e.More(); e.Next(), ++faces) lone = e.Current();
  if (shells.empty() && faces == 1) {
    TopoDS_Shell shell;
    BRep_Builder builder;
    builder.MakeShell(shell);
    builder.Add(shell, lone);
    return shell;
  }
  return makeError("", 0,
                   "found the facets and walls in " + std::to_string(shells.size()) + " shells and " +
                       std::to_string(shells.empty() ? faces : 0) + " loose faces, expected one shell");
}

Result<TopoDS_Shell> sew(const std::vector<TopoDS_Face>& faces) {
  BRepBuilderAPI_Sewing sewing(kSewToleranceMm);
  for (const TopoDS_Face& f : faces) sewing.Add(f);
  sewing.Perform();
  return onlyShell(sewing.SewedShape());
}

// The local z of the face's normal (as the face is oriented) at the middle of its parameters.
double normalZ(const TopoDS_Face& face) {
  BRepAdaptor_Surface s(face);
  gp_Pnt p;
  gp_Vec du, dv;
  s.D1(0.5 * (s.FirstUParameter() + s.LastUParameter()), 0.5 * (s.FirstVParameter() + s.LastVParameter()), p, du, dv);
  const gp_Vec n = du.Crossed(dv);
  const double z = n.Magnitude() > 0 ? n.Z() / n.Magnitude() : 0;
  return face.Orientation() == TopAbs_REVERSED ? -z : z;
}

// Turns the shell so its facets face the focus: a facet's mirror normal has a positive local z
// (it bisects the forward outgoing ray and the reversed incoming one); walls have z = 0.
TopoDS_Shell facingTheFocus(TopoDS_Shell shell) {
  for (TopExp_Explorer e(shell, TopAbs_FACE); e.More(); e.Next()) {
    const double z = normalZ(TopoDS::Face(e.Current()));
    if (std::abs(z) > 0.1) {
      if (z < 0) shell.Reverse();
      break;
    }
  }
  return shell;
}

// The part of the shell inside the cylinder of radius r about the axis.
Result<TopoDS_Shell> clipToDisk(const TopoDS_Shell& shell, double r, double zLo, double zHi) {
  const gp_Ax2 base(gp_Pnt(0, 0, zLo - 1), gp_Dir(0, 0, 1));
  const TopoDS_Shape cylinder = BRepPrimAPI_MakeCylinder(base, r, zHi - zLo + 2).Shape();
  BRepAlgoAPI_Common common(shell, cylinder);
  if (!common.IsDone() || common.HasErrors())
    return makeError("", 0, "found the round aperture's clip failed (Boolean common), expected the part inside");
  return onlyShell(common.Shape());
}

// From the local frame (x right, y up, z axis, origin at the focus) to the scene's.
gp_Trsf localToScene(const ReflectorSpec& spec) {
  const Vec3d right = cross(spec.up, spec.axis);
  const gp_Ax3 local(gp_Pnt(spec.focus.x, spec.focus.y, spec.focus.z), gp_Dir(spec.axis.x, spec.axis.y, spec.axis.z),
                     gp_Dir(right.x, right.y, right.z));
  gp_Trsf t;
  t.SetDisplacement(gp_Ax3(), local);
  return t;
}

}  // namespace

Result<TopoDS_Shape> makeReflector(const ReflectorSpec& spec) {
  std::vector<Facet> facets;
  double zLo = 0, zHi = 0;
  for (const FacetCell& cell : facetCells(spec)) {
    LAMPYRIS_ASSIGN_OR_RETURN(Facet f, buildFacet(cell, spec.focalMm));
    zLo = std::min(zLo, f.zLo);
    zHi = std::max(zHi, f.zHi);
    facets.push_back(std::move(f));
  }
  LAMPYRIS_ASSIGN_OR_RETURN(TopoDS_Shell shell, sew(facetsAndWalls(facets)));
  if (spec.apertureRadiusMm > 0) {
    LAMPYRIS_ASSIGN_OR_RETURN(shell, clipToDisk(shell, spec.apertureRadiusMm, zLo, zHi));
  }
  shell = facingTheFocus(shell);
  return BRepBuilderAPI_Transform(shell, localToScene(spec), true).Shape();
}

}  // namespace lampyris::cad::detail
