#include "tessellate.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <unordered_map>

#include <BRepAdaptor_Surface.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRepLProp_SLProps.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRepTools.hxx>
#include <BRep_Tool.hxx>
#include <Poly_Triangulation.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shell.hxx>

#include "mesh_checks.h"
#include "occt_session.h"
#include "surface_deviation.h"

namespace lampyris::cad::detail {

namespace {

// Vertices closer than this (millimetres) on face boundaries are one point of a shared edge.
constexpr double kWeldToleranceMm = 1e-6;
// Normals of two faces at a shared vertex this close are one smooth normal (merged vertex).
constexpr double kSmoothCosine = 1.0 - 1e-12;
// How far toward a triangle's centre (in (u,v), as a fraction) a singular vertex's normal is
// taken: small enough that the tilt is far below 1e-6 rad on any reasonable surface.
constexpr double kSingularStep = 1e-6;

Vec3d toVec(const gp_XYZ& p) { return {p.X(), p.Y(), p.Z()}; }

void meshShape(const TopoDS_Shape& shape, const TessellationSettings& s, double shapeUnitsPerMm) {
  IMeshTools_Parameters p;
  p.Deflection = s.chordalMm * shapeUnitsPerMm;
  p.Angle = s.angularDeg * std::numbers::pi / 180.0;
  p.Relative = false;
  p.InParallel = true;
  BRepMesh_IncrementalMesh mesher(shape, p);
}

struct FaceBuilder {
  Part& part;
  gp_Trsf placement;
  double scale;
  std::vector<uint32_t>& boundary;    // vertices on face boundaries: weld candidates
  std::vector<gp_Pnt2d>& uvOfVertex;  // per vertex, for the deviation probe's starting guess
  int facesWithoutSurface = 0;

  // Appends the face's triangulation; false if it has none.
  bool append(const TopoDS_Face& face) {
    TopLoc_Location loc;
    const Handle(Poly_Triangulation) tri = BRep_Tool::Triangulation(face, loc);
    if (tri.IsNull() || tri->NbTriangles() == 0) return false;
    const gp_Trsf nodeTrsf = loc.Transformation();
    const bool reversed = face.Orientation() == TopAbs_REVERSED;
    const bool exact = !BRep_Tool::Surface(face).IsNull() && tri->HasUVNodes();
    if (!exact) ++facesWithoutSurface;
    const auto base = static_cast<uint32_t>(part.positions.size());
    std::vector<bool> normalDefined(size_t(tri->NbNodes()), false);
    BRepAdaptor_Surface surface;
    if (exact) surface.Initialize(face, false);
    BRepLProp_SLProps props(2, 1e-12);
    if (exact) props.SetSurface(surface);
    for (int i = 1; i <= tri->NbNodes(); ++i) {
      const gp_Pnt p = tri->Node(i).Transformed(nodeTrsf);
      Vec3d n{};
      gp_Pnt2d uv;
      if (exact) {
        uv = tri->UVNode(i);
        props.SetParameters(uv.X(), uv.Y());
        if (props.IsNormalDefined()) {
          gp_Dir d = props.Normal();
          if (reversed) d.Reverse();
          d.Transform(placement);
          n = {d.X(), d.Y(), d.Z()};
          normalDefined[size_t(i - 1)] = true;
        }
      }
      part.positions.push_back(toVec(p.Transformed(placement).XYZ()) * scale);
      part.normals.push_back(n);
      uvOfVertex.push_back(uv);
    }
    std::unordered_map<uint64_t, int> edgeUses;
    for (int k = 1; k <= tri->NbTriangles(); ++k) {
      int a = 0, b = 0, c = 0;
      tri->Triangle(k).Get(a, b, c);
      if (reversed) std::swap(b, c);
      const std::array<uint32_t, 3> t{base + uint32_t(a - 1), base + uint32_t(b - 1), base + uint32_t(c - 1)};
      part.triangles.push_back(t);
      for (int e = 0; e < 3; ++e) {
        const uint32_t u = t[size_t(e)], v = t[size_t((e + 1) % 3)];
        ++edgeUses[(uint64_t(std::min(u, v)) << 32) | std::max(u, v)];
      }
      // At a singular point of the surface (an apex, a pole) the normal is the limit of the
      // normals around it: evaluate a hair inside each adjacent triangle and average. Without an
      // exact surface, the triangle normals are all there is.
      const Vec3d g = cross(part.positions[t[1]] - part.positions[t[0]], part.positions[t[2]] - part.positions[t[0]]);
      for (uint32_t v : t) {
        if (normalDefined[v - base]) continue;
        if (exact) {
          gp_XY centre = (tri->UVNode(a).XY() + tri->UVNode(b).XY() + tri->UVNode(c).XY()) / 3.0;
          const gp_XY here = uvOfVertex[v].XY();
          const gp_XY near = here + (centre - here) * kSingularStep;
          props.SetParameters(near.X(), near.Y());
          if (props.IsNormalDefined()) {
            gp_Dir d = props.Normal();
            if (reversed) d.Reverse();
            d.Transform(placement);
            part.normals[v] += Vec3d{d.X(), d.Y(), d.Z()};
            continue;
          }
        }
        part.normals[v] += normalize(g) * 1e-3;  // weak: only matters if no limit was found
      }
    }
    for (uint32_t v = base; v < part.positions.size(); ++v) {
      if (!normalDefined[v - base] && length(part.normals[v]) > 0) part.normals[v] = normalize(part.normals[v]);
    }
    for (const auto& [key, uses] : edgeUses) {
      if (uses != 1) continue;
      boundary.push_back(uint32_t(key >> 32));
      boundary.push_back(uint32_t(key & 0xffffffffu));
    }
    return true;
  }
};

// Merges coincident boundary vertices whose normals agree; links the others through `weld`.
void weldPart(Part& part, std::vector<uint32_t> boundary, std::vector<gp_Pnt2d>& uv, double tolerance) {
  std::sort(boundary.begin(), boundary.end());
  boundary.erase(std::unique(boundary.begin(), boundary.end()), boundary.end());
  const std::vector<uint32_t> rep = coincidentRepresentatives(part.positions, boundary, tolerance);
  std::vector<uint32_t> newIndex(part.positions.size());
  std::vector<Vec3d> positions, normals;
  std::vector<gp_Pnt2d> uvs;
  std::vector<uint32_t> weld;
  std::unordered_map<uint32_t, std::vector<uint32_t>> copiesOf;  // representative -> new vertices
  for (uint32_t v = 0; v < part.positions.size(); ++v) {
    const uint32_t r = rep[v];
    if (r != v) {
      bool merged = false;
      for (uint32_t w : copiesOf[r]) {
        if (dot(normals[w], part.normals[v]) >= kSmoothCosine) {
          newIndex[v] = w;
          merged = true;
          break;
        }
      }
      if (merged) continue;
    }
    const auto id = static_cast<uint32_t>(positions.size());
    newIndex[v] = id;
    positions.push_back(part.positions[r]);  // copies of a point are bit-identical
    normals.push_back(part.normals[v]);
    uvs.push_back(uv[v]);
    weld.push_back(r == v ? id : newIndex[r]);
    copiesOf[r].push_back(id);
  }
  for (auto& t : part.triangles)
    for (uint32_t& i : t) i = newIndex[i];
  part.positions = std::move(positions);
  part.normals = std::move(normals);
  part.weld = std::move(weld);
  uv = std::move(uvs);
}

bool comesFromSolid(const TopoDS_Shape& shape) {
  if (TopExp_Explorer(shape, TopAbs_SOLID).More()) return true;
  bool any = false;
  for (TopExp_Explorer s(shape, TopAbs_SHELL); s.More(); s.Next()) {
    if (!BRep_Tool::IsClosed(s.Current())) return false;
    any = true;
  }
  return any;
}

struct Meshed {
  Part part;
  int facesWithoutMesh = 0, facesWithoutSurface = 0;
};

Meshed meshLeaf(const ShapeLeaf& leaf, double scale, const ImportOptions& options) {
  meshShape(leaf.shape, options.tessellation, 1.0 / (scale / options.unitScale));
  Meshed m;
  Part& part = m.part;
  part.name = leaf.name;
  part.path = leaf.path;
  part.color = leaf.color;
  part.layer = leaf.layer;
  part.isSolid = comesFromSolid(leaf.shape);
  std::vector<uint32_t> boundary;
  std::vector<gp_Pnt2d> uv;
  const gp_Trsf placement = leaf.placement.Transformation();
  FaceBuilder builder{part, placement, scale, boundary, uv};
  std::vector<TopoDS_Face> meshedFaces;
  for (TopExp_Explorer e(leaf.shape, TopAbs_FACE); e.More(); e.Next()) {
    const TopoDS_Face& face = TopoDS::Face(e.Current());
    Face f;
    f.firstTriangle = static_cast<uint32_t>(part.triangles.size());
    if (!builder.append(face)) {
      ++m.facesWithoutMesh;
      continue;
    }
    f.triangleCount = static_cast<uint32_t>(part.triangles.size()) - f.firstTriangle;
    const int index = leaf.faces.FindIndex(face);
    if (index > 0) {
      const CadAttributes& a = leaf.faceAttributes[size_t(index - 1)];
      f.name = a.name;
      f.color = a.color ? a.color : leaf.color;
      f.layer = a.layer ? a.layer : leaf.layer;
    } else {
      f.color = leaf.color;
      f.layer = leaf.layer;
    }
    part.faces.push_back(f);
    meshedFaces.push_back(face);
  }
  m.facesWithoutSurface = builder.facesWithoutSurface;
  weldPart(part, boundary, uv, kWeldToleranceMm * options.unitScale);
  part.checks = checkTriangles(weldedTriangles(part), part.positions);
  if (options.measureDeviation) {
    for (size_t i = 0; i < part.faces.size(); ++i)
      part.faces[i].maxDeviation = faceDeviation(meshedFaces[i], part, part.faces[i], uv, placement, scale);
  }
  return m;
}

// The leaf with its faces sewn; face attributes follow the sewing history.
std::optional<ShapeLeaf> sewLeaf(const ShapeLeaf& leaf, double shapeUnitsPerMm) {
  BRepBuilderAPI_Sewing sewing(1e-3 * shapeUnitsPerMm);
  sewing.Add(leaf.shape);
  sewing.Perform();
  TopoDS_Shape sewn = sewing.SewedShape();
  if (sewn.IsNull()) return std::nullopt;
  ShapeLeaf out = leaf;
  out.shape = sewn;
  out.faces.Clear();
  TopExp::MapShapes(sewn, TopAbs_FACE, out.faces);
  out.faceAttributes.assign(size_t(out.faces.Extent()), CadAttributes{});
  for (int i = 1; i <= leaf.faces.Extent(); ++i) {
    const TopoDS_Shape& old = leaf.faces(i);
    const TopoDS_Shape now = sewing.IsModified(old) ? sewing.Modified(old) : old;
    const int j = out.faces.FindIndex(now);
    if (j > 0) out.faceAttributes[size_t(j - 1)] = leaf.faceAttributes[size_t(i - 1)];
  }
  BRepTools::Clean(out.shape);  // the sewn edges need a fresh mesh
  return out;
}

}  // namespace

Result<Part> tessellateLeaf(const ShapeLeaf& leaf, double scale, const ImportOptions& options,
                            std::vector<std::string>& warnings) {
  return guardOcct("", "meshing part '" + leaf.path + "'", [&]() -> Result<Part> {
    Meshed m = meshLeaf(leaf, scale, options);
    if (m.part.checks.freeEdges > 0 && leaf.faces.Extent() > 1) {
      const double shapeUnitsPerMm = options.unitScale / scale;
      if (auto sewn = sewLeaf(leaf, shapeUnitsPerMm)) {
        Meshed s = meshLeaf(*sewn, scale, options);
        if (s.part.checks.freeEdges < m.part.checks.freeEdges) {
          warnings.push_back("part '" + leaf.path + "': faces sewn, free edges " +
                             std::to_string(m.part.checks.freeEdges) + " -> " +
                             std::to_string(s.part.checks.freeEdges));
          m = std::move(s);
        }
      }
    }
    if (m.facesWithoutMesh > 0)
      warnings.push_back("part '" + leaf.path + "': " + std::to_string(m.facesWithoutMesh) +
                         " face(s) could not be meshed");
    if (m.facesWithoutSurface > 0)
      warnings.push_back("part '" + leaf.path + "': " + std::to_string(m.facesWithoutSurface) +
                         " face(s) have no exact surface; their normals come from the mesh");
    return std::move(m.part);
  });
}

}  // namespace lampyris::cad::detail
