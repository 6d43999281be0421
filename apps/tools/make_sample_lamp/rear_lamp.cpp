#include "rear_lamp.h"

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
#include <gp_Circ.hxx>
#include <gp_Pln.hxx>

namespace lampyris::samplelamp {

namespace {

// Geometry, mm.
constexpr double kFocal = 3.0;                                           // paraboloid focal length
constexpr double kCupInnerY = -0.2;                                      // cups start just in front of the board
constexpr double kAperture = 12.0;                                       // cup aperture radius
constexpr double kWebY = kFocal - kAperture * kAperture / (4 * kFocal);  // = -9
constexpr std::array<double, 5> kLedX{-52, -26, 0, 26, 52};
constexpr std::array<double, 2> kLedZ{16, -16};
constexpr double kPillowPitch = 8.0, kPillowRadius = 9.0, kPillowHeight = 1.5;
constexpr double kLensHalfX = 72, kLensHalfZ = 36, kLensThickness = 3, kLensInnerY = -22;

const cad::Rgb8 kHousingGrey{60, 60, 60}, kAluminium{200, 200, 200}, kBoardGreen{30, 110, 50}, kLensRed{200, 16, 46};

TopoDS_Shape box(double x0, double y0, double z0, double x1, double y1, double z1) {
  return BRepPrimAPI_MakeBox(gp_Pnt(x0, y0, z0), gp_Pnt(x1, y1, z1)).Shape();
}

TopoDS_Shape housing() {
  const TopoDS_Shape outer = box(-75, -21.5, -40, 75, 35, 40);
  const TopoDS_Shape cavity = box(-72.5, -23, -36.5, 72.5, 32, 36.5);  // open toward -y
  return BRepAlgoAPI_Cut(outer, cavity).Shape();
}

// Paraboloid cups around each LED and the web at their apertures, sewn into one shell.
cad::StepPartSpec reflector() {
  cad::StepPartSpec part{"Reflector", {}, kAluminium, std::string("REFLECTOR"), gp_Trsf(), {}};
  BRepBuilderAPI_Sewing sewing(1e-6);
  std::vector<TopoDS_Face> cups;
  const double rInner = std::sqrt(4 * kFocal * (kFocal - kCupInnerY));
  gp_Pln webPlane(gp_Pnt(0, kWebY, 0), gp_Dir(0, -1, 0));
  BRepBuilderAPI_MakePolygon outline(gp_Pnt(-72, kWebY, -36), gp_Pnt(72, kWebY, -36), gp_Pnt(72, kWebY, 36),
                                     gp_Pnt(-72, kWebY, 36), true);
  BRepBuilderAPI_MakeFace web(webPlane, outline.Wire(), true);
  for (double z : kLedZ) {
    for (double x : kLedX) {
      // Vertex behind the LED, opening toward -y: focus at (x, 0, z).
      const gp_Ax2 frame(gp_Pnt(x, kFocal, z), gp_Dir(0, 0, 1), gp_Dir(0, -1, 0));
      cups.push_back(cad::makeParaboloidFace(frame, kFocal, rInner, kAperture));
      gp_Circ hole(gp_Ax2(gp_Pnt(x, kWebY, z), gp_Dir(0, -1, 0)), kAperture);
      TopoDS_Wire holeWire = BRepBuilderAPI_MakeWire(BRepBuilderAPI_MakeEdge(hole).Edge()).Wire();
      web.Add(TopoDS::Wire(holeWire.Reversed()));
    }
  }
  for (const TopoDS_Face& c : cups) sewing.Add(c);
  sewing.Add(web.Face());
  sewing.Perform();
  part.shape = sewing.SewedShape();
  // Name the faces after sewing: cups are the non-planar faces, in build order.
  int cup = 0;
  for (TopExp_Explorer e(part.shape, TopAbs_FACE); e.More(); e.Next()) {
    const TopoDS_Face f = TopoDS::Face(e.Current());
    const bool planar = BRepAdaptor_Surface(f).GetType() == GeomAbs_Plane;
    part.faces.push_back({f, planar ? "Reflector_Web" : "Reflector_Cup_" + std::to_string(++cup), std::nullopt});
  }
  return part;
}

// The lens in its own frame: inner face at y = 0 with the pillows toward +y, exit face at
// y = -thickness. Every pillow cell is the same column (cell prism clipped by the pillow
// sphere), so one boolean gives the column and translated copies give the rest; the lens is
// the sewn skin of the columns (their tops, bottoms and the sides on the border), with
// coplanar pieces unified. This avoids a 162-sphere boolean that OpenCASCADE takes minutes on.
TopoDS_Shape lens() {
  const double h = kPillowPitch / 2;
  const TopoDS_Shape prism = box(-h, -kLensThickness, -h, h, 2 * kPillowHeight, h);
  const TopoDS_Shape sphere =
      BRepPrimAPI_MakeSphere(gp_Pnt(0, kPillowHeight - kPillowRadius, 0), kPillowRadius).Shape();
  const TopoDS_Shape column = BRepAlgoAPI_Common(prism, sphere).Shape();
  BRepBuilderAPI_Sewing sewing(1e-6);
  for (double x = -kLensHalfX + h; x < kLensHalfX; x += kPillowPitch) {
    for (double z = -kLensHalfZ + h; z < kLensHalfZ; z += kPillowPitch) {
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
          const double half = std::abs(n.X()) > 0.5 ? kLensHalfX : kLensHalfZ;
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

cad::StepPartSpec lensPart() {
  cad::StepPartSpec part{"Lens_Outer", lens(), kLensRed, std::string("LENS"), gp_Trsf(), {}};
  part.placement.SetTranslation(gp_Vec(0, kLensInnerY, 0));
  for (TopExp_Explorer e(part.shape, TopAbs_FACE); e.More(); e.Next()) {
    const TopoDS_Face f = TopoDS::Face(e.Current());
    BRepAdaptor_Surface s(f);
    std::string name = "Lens_Side";
    if (s.GetType() == GeomAbs_Sphere)
      name = "Lens_Pillow";
    else if (s.GetType() == GeomAbs_Plane && std::abs(std::abs(s.Plane().Axis().Direction().Y()) - 1) < 1e-12 &&
             s.Plane().Location().Y() < -kLensThickness / 2)
      name = "Lens_Exit";
    else if (s.GetType() == GeomAbs_Plane && std::abs(std::abs(s.Plane().Axis().Direction().Y()) - 1) < 1e-12)
      name = "Lens_Inner_Flat";
    part.faces.push_back({f, name, std::nullopt});
  }
  return part;
}

}  // namespace

Result<RearLamp> buildRearLamp() {
  try {
    RearLamp lamp;
    lamp.parts.push_back({"Housing", housing(), kHousingGrey, std::string("HOUSING"), gp_Trsf(), {}});
    lamp.parts.push_back(reflector());
    lamp.parts.push_back(
        {"LED_Board", box(-70, 0, -34, 70, 1.6, 34), kBoardGreen, std::string("ELECTRONICS"), gp_Trsf(), {}});
    lamp.parts.push_back(lensPart());
    int n = 0;
    for (double z : kLedZ)
      for (double x : kLedX) lamp.leds.push_back({"led" + std::to_string(++n), {x, 0.0, z}, {0.0, -1.0, 0.0}});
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
