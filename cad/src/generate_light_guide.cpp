// The light guide generator: a round rod swept along a smooth curve through the spec's points,
// flat faces at both ends, and V grooves (the prisms) cut across it on one side, every pitch
// along the curve. The rod's wall is first cut into bands (so the mesher is fast), then all the
// grooves are cut in one boolean, as a few compounds that do not overlap themselves.
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepAlgoAPI_Splitter.hxx>
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepOffsetAPI_MakePipe.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <BRep_Builder.hxx>
#include <GCPnts_AbscissaPoint.hxx>
#include <GC_MakeSegment.hxx>
#include <GeomAPI_Interpolate.hxx>
#include <GeomAdaptor_Curve.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_BoundedCurve.hxx>
#include <Geom_TrimmedCurve.hxx>
#include <TColgp_HArray1OfPnt.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_ListOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <algorithm>
#include <cmath>
#include <gp_Pln.hxx>
#include <numbers>
#include <string>
#include <vector>

#include "generators.h"
#include "lampyris/cad/guide_prisms.h"
#include "occt_session.h"

namespace lampyris::cad {

namespace {

// How far a groove's tool runs out beyond the rod's surface, so its faces cut clean through it.
constexpr double kToolBeyondSurfaceMm = 0.5;

gp_Pnt toPnt(const Vec3d& p) { return {p.x, p.y, p.z}; }
gp_Vec toVec(const Vec3d& v) { return {v.x, v.y, v.z}; }

// The guide's axis: the segment between two points, else the interpolating B-spline (C2, through
// every point, free end tangents).
Handle(Geom_BoundedCurve) makeSpineCurve(const LightGuideSpec& spec) {
  if (spec.pathMm.size() == 2) {
    const Handle(Geom_TrimmedCurve) segment = GC_MakeSegment(toPnt(spec.pathMm[0]), toPnt(spec.pathMm[1])).Value();
    return Handle(Geom_BoundedCurve)(segment.get());
  }
  Handle(TColgp_HArray1OfPnt) points = new TColgp_HArray1OfPnt(1, int(spec.pathMm.size()));
  for (size_t i = 0; i < spec.pathMm.size(); ++i) points->SetValue(int(i) + 1, toPnt(spec.pathMm[i]));
  GeomAPI_Interpolate interpolate(points, Standard_False, 1e-7);
  interpolate.Perform();
  if (!interpolate.IsDone()) throw Standard_Failure("the path's points could not be interpolated");
  const Handle(Geom_BSplineCurve) curve = interpolate.Curve();
  return Handle(Geom_BoundedCurve)(curve.get());
}

// The rod: an exact cylinder for a straight guide, else a circle swept along the curve in the
// corrected Frenet frame (no twist of the profile); the end faces are the profile's planes.
TopoDS_Shape makeRod(const LightGuideSpec& spec, const Handle(Geom_BoundedCurve) & curve) {
  const double radius = spec.diameterMm / 2;
  gp_Pnt start;
  gp_Vec tangent;
  curve->D1(curve->FirstParameter(), start, tangent);
  const gp_Ax2 startFrame(start, gp_Dir(tangent));
  if (spec.pathMm.size() == 2) {
    const double rodLength = length(spec.pathMm[1] - spec.pathMm[0]);
    return BRepPrimAPI_MakeCylinder(startFrame, radius, rodLength).Solid();
  }
  const TopoDS_Wire spine = BRepBuilderAPI_MakeWire(BRepBuilderAPI_MakeEdge(curve)).Wire();
  const TopoDS_Edge circle = BRepBuilderAPI_MakeEdge(gp_Circ(startFrame, radius)).Edge();
  const TopoDS_Face profile = BRepBuilderAPI_MakeFace(BRepBuilderAPI_MakeWire(circle).Wire()).Face();
  BRepOffsetAPI_MakePipe pipe(spine, profile, GeomFill_IsCorrectedFrenet);
  pipe.Build();
  if (!pipe.IsDone()) throw Standard_Failure("the rod could not be swept along the path");
  return pipe.Shape();
}

// Where a prism sits: its point on the axis, the axis' direction and the side direction across it.
struct PrismFrame {
  gp_Pnt point;
  gp_Dir tangent, side;
};

Result<PrismFrame> prismFrameAt(const GeomAdaptor_Curve& axis, double arcMm, const Vec3d& side) {
  GCPnts_AbscissaPoint at(axis, arcMm, axis.FirstParameter());
  if (!at.IsDone()) throw Standard_Failure("no point on the path at a prism's station");
  PrismFrame frame;
  gp_Vec tangent;
  axis.D1(at.Parameter(), frame.point, tangent);
  frame.tangent = gp_Dir(tangent);
  const gp_Vec given = toVec(side);
  const gp_Vec across = given - gp_Vec(frame.tangent) * given.Dot(gp_Vec(frame.tangent));
  if (across.Magnitude() < 1e-6 * given.Magnitude())
    return makeError("", 0,
                     "found the prism side along the guide at " + std::to_string(arcMm) +
                         " mm from its input face, expected a direction across it");
  frame.side = gp_Dir(across);
  return frame;
}

// A V groove as a tool: the triangle in the plane of the axis and the side, its apex `depth`
// below the rod's surface and its two faces at `angle` to the axis, running out 0.5 mm beyond the
// surface, extruded straight across the rod (beyond its diameter on both sides).
TopoDS_Shape makeGroove(const PrismFrame& frame, double radius, double depth, double angleRad) {
  const double slant = (depth + kToolBeyondSurfaceMm) / std::sin(angleRad);
  const gp_Vec t(frame.tangent), n(frame.side);
  const gp_Vec across = t.Crossed(n).Normalized() * (radius + 1);
  const gp_Pnt apex = frame.point.Translated(n * (radius - depth) - across);
  const gp_Pnt upstream = apex.Translated((-t * std::cos(angleRad) + n * std::sin(angleRad)) * slant);
  const gp_Pnt downstream = apex.Translated((t * std::cos(angleRad) + n * std::sin(angleRad)) * slant);
  const TopoDS_Wire triangle = BRepBuilderAPI_MakePolygon(upstream, apex, downstream, Standard_True).Wire();
  const TopoDS_Face section = BRepBuilderAPI_MakeFace(triangle, Standard_True).Face();
  return BRepPrimAPI_MakePrism(section, across * 2).Shape();
}

// The grooves of depth > 0 as a few compounds, groove i in compound i mod k: a compound must not
// overlap itself (a boolean's tool that does leaves the overlaps uncut), and neighbouring grooves
// wider than the pitch do, so k is the number of pitches the widest tool spans, plus one.
Result<std::vector<TopoDS_Compound>> makeGrooves(const LightGuideSpec& spec, const Handle(Geom_BoundedCurve) & curve) {
  const GeomAdaptor_Curve axis(curve);
  const double length = GCPnts_AbscissaPoint::Length(axis);
  const std::vector<double> stations = prismStationsMm(spec, length);
  LAMPYRIS_ASSIGN_OR_RETURN(const std::vector<double> depths, prismDepthsMm(spec, stations.size()));
  const double angle = spec.prisms->angleDeg * std::numbers::pi / 180;
  double deepest = 0;
  for (double d : depths) deepest = std::max(deepest, d);
  const double widestTool = 2 * (deepest + kToolBeyondSurfaceMm) / std::tan(angle);
  const auto groups = size_t(std::floor(widestTool / spec.prisms->pitchMm)) + 1;
  BRep_Builder builder;
  std::vector<TopoDS_Compound> grooves(std::min(groups, std::max<size_t>(stations.size(), 1)));
  for (TopoDS_Compound& c : grooves) builder.MakeCompound(c);
  for (size_t i = 0; i < stations.size(); ++i) {
    if (!(depths[i] > 0)) continue;
    LAMPYRIS_ASSIGN_OR_RETURN(const PrismFrame frame, prismFrameAt(axis, stations[i], spec.prisms->side));
    builder.Add(grooves[i % grooves.size()], makeGroove(frame, spec.diameterMm / 2, depths[i], angle));
  }
  return grooves;
}

// The one solid of a boolean's result.
Result<TopoDS_Shape> onlySolid(const TopoDS_Shape& shape) {
  TopExp_Explorer solids(shape, TopAbs_SOLID);
  if (!solids.More()) return makeError("", 0, "found no solid after cutting the prisms, expected one");
  const TopoDS_Shape solid = solids.Current();
  solids.Next();
  if (solids.More()) return makeError("", 0, "found the guide cut in several solids by its prisms, expected one");
  return solid;
}

// The rod's wall cut into bands of about kBandMm along the curve, by planes across it halfway
// between two prisms: OpenCASCADE's mesher takes minutes on a wall face with a hundred groove
// holes (its Delaunay checks each hole's links against the others), a fraction of a second on
// ten bands of ten. The rod is split at the planes and its pieces glued back into one solid:
// the shared disks go, the circles they leave on the wall stay as the bands' edges.
constexpr double kBandMm = 10;

Result<TopoDS_Shape> splitWallIntoBands(const TopoDS_Shape& rod, const GeomAdaptor_Curve& axis,
                                        const std::vector<double>& stations, double pitch, double radius) {
  const size_t perBand = std::max<size_t>(1, size_t(std::lround(kBandMm / pitch)));
  TopTools_ListOfShape planes;
  for (size_t i = perBand - 1; i + 1 < stations.size(); i += perBand) {
    gp_Pnt point;
    gp_Vec tangent;
    axis.D1(GCPnts_AbscissaPoint(axis, stations[i] + pitch / 2, axis.FirstParameter()).Parameter(), point, tangent);
    const double half = radius + 1;
    planes.Append(BRepBuilderAPI_MakeFace(gp_Pln(point, gp_Dir(tangent)), -half, half, -half, half).Face());
  }
  if (planes.IsEmpty()) return rod;
  TopTools_ListOfShape arguments, pieces, rest;
  arguments.Append(rod);
  BRepAlgoAPI_Splitter splitter;
  splitter.SetArguments(arguments);
  splitter.SetTools(planes);
  splitter.Build();
  if (!splitter.IsDone() || splitter.HasErrors())
    return makeError("", 0, "splitting the guide's wall into bands failed");
  for (TopExp_Explorer solid(splitter.Shape(), TopAbs_SOLID); solid.More(); solid.Next())
    pieces.Append(solid.Current());
  arguments.Clear();
  arguments.Append(pieces.First());
  for (auto it = ++pieces.cbegin(); it != pieces.cend(); ++it) rest.Append(*it);
  BRepAlgoAPI_Fuse glue;
  glue.SetArguments(arguments);
  glue.SetTools(rest);
  glue.SetGlue(BOPAlgo_GlueShift);  // the pieces only touch, face to face
  glue.Build();
  if (!glue.IsDone() || glue.HasErrors()) return makeError("", 0, "gluing the guide's bands back together failed");
  return onlySolid(glue.Shape());
}

Result<TopoDS_Shape> cutGrooves(const TopoDS_Shape& rod, const std::vector<TopoDS_Compound>& grooves) {
  TopTools_ListOfShape arguments, tools;
  arguments.Append(rod);
  for (const TopoDS_Compound& group : grooves)
    if (group.NbChildren() > 0) tools.Append(group);
  if (tools.IsEmpty()) return rod;
  BRepAlgoAPI_Cut cut;
  cut.SetArguments(arguments);
  cut.SetTools(tools);
  cut.SetUseOBB(Standard_True);  // many small tools along a long rod: oriented boxes prune pairs
  cut.Build();
  if (!cut.IsDone() || cut.HasErrors()) return makeError("", 0, "cutting the prisms into the guide failed");
  return onlySolid(cut.Shape());
}

}  // namespace

Result<double> lightGuideLengthMm(const LightGuideSpec& spec) {
  if (spec.pathMm.size() < 2) return makeError("", 0, "found a path of fewer than 2 points, expected 2 or more");
  return detail::guardOcct("", "measuring the light guide's path", [&]() -> Result<double> {
    return GCPnts_AbscissaPoint::Length(GeomAdaptor_Curve(makeSpineCurve(spec)));
  });
}

namespace detail {

Result<TopoDS_Shape> makeLightGuide(const LightGuideSpec& spec) {
  const Handle(Geom_BoundedCurve) curve = makeSpineCurve(spec);
  LAMPYRIS_ASSIGN_OR_RETURN(const TopoDS_Shape rod, onlySolid(makeRod(spec, curve)));
  if (!spec.prisms) return rod;
  LAMPYRIS_ASSIGN_OR_RETURN(const std::vector<TopoDS_Compound> grooves, makeGrooves(spec, curve));
  const GeomAdaptor_Curve axis(curve);
  const std::vector<double> stations = prismStationsMm(spec, GCPnts_AbscissaPoint::Length(axis));
  LAMPYRIS_ASSIGN_OR_RETURN(const TopoDS_Shape banded,
                            splitWallIntoBands(rod, axis, stations, spec.prisms->pitchMm, spec.diameterMm / 2));
  return cutGrooves(banded, grooves);
}

}  // namespace detail

}  // namespace lampyris::cad
