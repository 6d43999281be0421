#include "surface_deviation.h"

#include <algorithm>
#include <cmath>

#include <BRep_Tool.hxx>
#include <GeomAPI_ProjectPointOnSurf.hxx>
#include <Geom_Surface.hxx>
#include <Precision.hxx>
#include <ShapeAnalysis_Surface.hxx>
#include <Standard_Failure.hxx>
#include <TopoDS.hxx>

namespace lampyris::cad::detail {

namespace {

// Newton's method on |S(u,v) - p|^2 from a starting (u,v), on the untrimmed surface (a chord
// midpoint next to a boundary projects just outside the face's parameter range). Returns the
// distance to the surface point it converges to, or infinity when it does not converge.
double newtonDistance(const Handle(Geom_Surface) & s, const gp_Pnt& p, gp_Pnt2d uv) {
  for (int iteration = 0; iteration < 30; ++iteration) {
    gp_Pnt q;
    gp_Vec su, sv, suu, svv, suv;
    s->D2(uv.X(), uv.Y(), q, su, sv, suu, svv, suv);
    const gp_Vec r(p, q);
    const double fu = r.Dot(su), fv = r.Dot(sv);
    const double a = su.Dot(su) + r.Dot(suu), b = su.Dot(sv) + r.Dot(suv), c = sv.Dot(sv) + r.Dot(svv);
    const double det = a * c - b * b;
    if (!(std::abs(det) > 1e-300)) return INFINITY;
    const double du = (c * fu - b * fv) / det, dv = (a * fv - b * fu) / det;
    uv.SetCoord(uv.X() - du, uv.Y() - dv);
    if (std::abs(du) + std::abs(dv) < 1e-14 * (1 + std::abs(uv.X()) + std::abs(uv.Y()))) {
      return p.Distance(s->Value(uv.X(), uv.Y()));
    }
  }
  return INFINITY;
}

}  // namespace

double faceDeviation(const TopoDS_Face& face, const Part& part, const Face& f, const std::vector<gp_Pnt2d>& uv,
                     const gp_Trsf& placement, double scale) {
  const Handle(Geom_Surface) surface = BRep_Tool::Surface(TopoDS::Face(face.Moved(TopLoc_Location(placement))));
  if (surface.IsNull()) return -1;
  // Each estimate is the distance to an actual surface point, so each bounds the true distance
  // from above and so does their minimum. First Newton started at the vertex's own (u,v) (exact
  // for vertices, close for midpoints); the global projections only when it does not land close.
  ShapeAnalysis_Surface analysis(surface);
  const double closeEnough = 1e-4 / scale;
  auto distance = [&](const gp_Pnt& point, const gp_Pnt2d& hint) {
    double d = INFINITY;
    try {
      d = newtonDistance(surface, point, hint);
      if (d > closeEnough) {
        analysis.ValueOfUV(point, 1e-10);
        if (std::isfinite(analysis.Gap())) d = std::min(d, analysis.Gap());
        GeomAPI_ProjectPointOnSurf global(point, surface, Precision::Confusion());
        if (global.IsDone() && global.NbPoints() > 0) d = std::min(d, global.LowerDistance());
      }
    } catch (const Standard_Failure&) {  // a projection that fails leaves the others' answer
    }
    return d;
  };
  double worst = 0;
  auto measure = [&](const Vec3d& p, const gp_Pnt2d& hint) {
    const Vec3d q = p / scale;
    worst = std::max(worst, distance(gp_Pnt(q.x, q.y, q.z), hint) * scale);
  };
  for (uint32_t k = f.firstTriangle; k < f.firstTriangle + f.triangleCount; ++k) {
    const auto& t = part.triangles[k];
    for (int e = 0; e < 3; ++e) {
      const uint32_t a = t[size_t(e)], b = t[size_t((e + 1) % 3)];
      measure(part.positions[a], uv[a]);
      if (a < b) {  // each edge once; start at an end's (u,v): the mean may straddle a seam
        measure((part.positions[a] + part.positions[b]) * 0.5, uv[a]);
      }
    }
  }
  return worst;
}

}  // namespace lampyris::cad::detail
