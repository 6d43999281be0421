#include "sample_parts.h"

#include <BRepAdaptor_Surface.hxx>
#include <BRepAlgoAPI_Common.hxx>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepBuilderAPI_MakeSolid.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRepBuilderAPI_Transform.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepLib.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <ShapeUpgrade_UnifySameDomain.hxx>
#include <Standard_Failure.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Solid.hxx>
#include <cmath>
#include <gp_Circ.hxx>
#include <gp_Pln.hxx>

namespace lampyris::samplelamp {

TopoDS_Shape box(double x0, double y0, double z0, double x1, double y1, double z1) {
  return BRepPrimAPI_MakeBox(gp_Pnt(x0, y0, z0), gp_Pnt(x1, y1, z1)).Shape();
}

TopoDS_Shape openHousing(const TopoDS_Shape& outer, const std::vector<TopoDS_Shape>& cavities) {
  TopoDS_Shape shape = outer;
  for (const TopoDS_Shape& c : cavities) shape = BRepAlgoAPI_Cut(shape, c).Shape();
  return shape;
}

// Paraboloid cups around each LED and the web at their apertures, sewn into one shell.
cad::StepPartSpec cupReflector(const CupArray& cups) {
  cad::StepPartSpec part{cups.partName, {}, kAluminium, std::string("REFLECTOR"), gp_Trsf(), {}};
  BRepBuilderAPI_Sewing sewing(1e-6);
  std::vector<TopoDS_Face> faces;
  const double rInner = std::sqrt(4 * kCupFocal * (kCupFocal - kCupInnerY));
  const auto& [x0, z0, x1, z1] = cups.web;
  gp_Pln webPlane(gp_Pnt(0, kCupWebY, 0), gp_Dir(0, -1, 0));
  BRepBuilderAPI_MakePolygon outline(gp_Pnt(x0, kCupWebY, z0), gp_Pnt(x1, kCupWebY, z0), gp_Pnt(x1, kCupWebY, z1),
                                     gp_Pnt(x0, kCupWebY, z1), true);
  BRepBuilderAPI_MakeFace web(webPlane, outline.Wire(), true);
  for (const auto& [x, z] : cups.ledXZ) {
    // Vertex behind the LED, opening toward -y: focus at (x, 0, z).
    const gp_Ax2 frame(gp_Pnt(x, kCupFocal, z), gp_Dir(0, 0, 1), gp_Dir(0, -1, 0));
    faces.push_back(cad::makeParaboloidFace(frame, kCupFocal, rInner, kCupAperture));
    gp_Circ hole(gp_Ax2(gp_Pnt(x, kCupWebY, z), gp_Dir(0, -1, 0)), kCupAperture);
    TopoDS_Wire holeWire = BRepBuilderAPI_MakeWire(BRepBuilderAPI_MakeEdge(hole).Edge()).Wire();
    web.Add(TopoDS::Wire(holeWire.Reversed()));
  }
  for (const TopoDS_Face& c : faces) sewing.Add(c);
  sewing.Add(web.Face());
  sewing.Perform();
  part.shape = sewing.SewedShape();
  // Name the faces after sewing: cups are the non-planar faces, in build order.
  int cup = 0;
  for (TopExp_Explorer e(part.shape, TopAbs_FACE); e.More(); e.Next()) {
    const TopoDS_Face f = TopoDS::Face(e.Current());
    const bool planar = BRepAdaptor_Surface(f).GetType() == GeomAbs_Plane;
    part.faces.push_back(
        {f, planar ? cups.facePrefix + "_Web" : cups.facePrefix + "_Cup_" + std::to_string(++cup), std::nullopt});
  }
  return part;
}

namespace {

// The lens in its own frame: inner face at y = 0 with the pillows toward +y, exit face at
// y = -thickness. Every pillow cell is the same column (cell prism clipped by the pillow
// sphere), so one boolean gives the column and translated copies give the rest; the lens is
// the sewn skin of the columns (their tops, bottoms and the sides on the border), with
// coplanar pieces unified. This avoids a boolean with hundreds of spheres, which OpenCASCADE
// takes minutes on.
TopoDS_Shape lensSolid(const PillowLens& l) {
  const double hx = l.pitchX / 2, hz = l.pitchZ / 2;
  const TopoDS_Shape prism = box(-hx, -l.thickness, -hz, hx, 2 * l.height, hz);
  const TopoDS_Shape sphere = BRepPrimAPI_MakeSphere(gp_Pnt(0, l.height - l.radius, 0), l.radius).Shape();
  const TopoDS_Shape column = BRepAlgoAPI_Common(prism, sphere).Shape();
  BRepBuilderAPI_Sewing sewing(1e-6);
  for (double x = -l.halfX + hx; x < l.halfX; x += l.pitchX) {
    for (double z = -l.halfZ + hz; z < l.halfZ; z += l.pitchZ) {
      gp_Trsf move;
      move.SetTranslation(gp_Vec(x, 0, z));
      const TopoDS_Shape copy = BRepBuilderAPI_Transform(column, move, true).Shape();
      for (TopExp_Explorer e(copy, TopAbs_FACE); e.More(); e.Next()) {
        const TopoDS_Face f = TopoDS::Face(e.Current());
        BRepAdaptor_Surface s(f);
        if (s.GetType() == GeomAbs_Plane) {
          // Keep a side face only on the lens border; keep the bottom (exit) pieces.
          const gp_Dir n = s.Plane().Axis().Direction();
          const double c = std::abs(n.X()) > 0.5 ? s.Plane().Location().X() : s.Plane().Location().Z();
          const bool bottom = std::abs(n.Y()) > 0.5;
          const double half = std::abs(n.X()) > 0.5 ? l.halfX : l.halfZ;
          if (!bottom && std::abs(std::abs(c) - half) > 1e-9) continue;
        }
        sewing.Add(f);
      }
    }
  }
  sewing.Perform();
  TopExp_Explorer shellIt(sewing.SewedShape(), TopAbs_SHELL);
  if (!shellIt.More()) throw Standard_Failure("sewing the lens gave no shell");
  BRepBuilderAPI_MakeSolid makeSolid(TopoDS::Shell(shellIt.Current()));
  TopoDS_Solid solid = makeSolid.Solid();
  BRepLib::OrientClosedSolid(solid);
  ShapeUpgrade_UnifySameDomain unify(solid, true, true, true);
  unify.Build();
  TopExp_Explorer result(unify.Shape(), TopAbs_SOLID);
  if (!result.More()) throw Standard_Failure("the lens gave no solid");
  return result.Current();
}

}  // namespace

cad::StepPartSpec pillowLens(const PillowLens& l) {
  cad::StepPartSpec part{l.partName, lensSolid(l), l.color, std::string("LENS"), gp_Trsf(), {}};
  part.placement.SetTranslation(l.innerCenter);
  for (TopExp_Explorer e(part.shape, TopAbs_FACE); e.More(); e.Next()) {
    const TopoDS_Face f = TopoDS::Face(e.Current());
    BRepAdaptor_Surface s(f);
    const bool facesY =
        s.GetType() == GeomAbs_Plane && std::abs(std::abs(s.Plane().Axis().Direction().Y()) - 1) < 1e-12;
    std::string name = "_Side";
    if (s.GetType() == GeomAbs_Sphere)
      name = "_Pillow";
    else if (facesY && s.Plane().Location().Y() < -l.thickness / 2)
      name = "_Exit";
    else if (facesY)
      name = "_Inner_Flat";
    part.faces.push_back({f, l.facePrefix + name, std::nullopt});
  }
  return part;
}

Result<SampleLamp> buildChecked(const std::function<SampleLamp()>& build) {
  try {
    SampleLamp lamp = build();
    for (const auto& p : lamp.parts) {
      if (!BRepCheck_Analyzer(p.shape).IsValid())
        return Error{"", 0, 0, "built part '" + p.name + "' is not a valid shape"};
    }
    return lamp;
  } catch (const Standard_Failure& e) {
    return Error{"", 0, 0, std::string("building the sample lamp: ") + e.GetMessageString()};
  }
}

}  // namespace lampyris::samplelamp
