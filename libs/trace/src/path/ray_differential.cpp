#include "lampyris/trace/path/ray_differential.h"

#include <cmath>

namespace lampyris {

namespace {

// A ray within this of its plane's direction (|cos|) carries no footprint onto it.
constexpr double kGrazing = 1e-6;

bool finite(const Vec3d& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// The new direction's change for a change dwo of wo (and dn of n, n on wo's side): the mirror
// wi = 2(wo·n)n − wo, or the refraction wi = −wo/η + μn with μ = cosI/η − cosT.
Vec3d turned(const Vec3d& wo, const Vec3d& n, const Vec3d& wi, const Vec3d& dwo, const Vec3d& dn, bool refracted,
             double eta) {
  const double cosI = dot(wo, n), dcos = dot(dwo, n) + dot(wo, dn);
  if (!refracted) return -dwo + (dn * cosI + n * dcos) * 2;
  const double e = 1 / eta, cosT = std::abs(dot(wi, n));
  const double mu = e * cosI - cosT, dmu = (e - e * e * cosI / cosT) * dcos;
  return -dwo * e + dn * mu + n * dmu;
}

}  // namespace

void RayDifferential::transfer(const Vec3d& dir, double t, const Vec3d& ng) {
  if (!valid) return;
  const double dn = dot(dir, ng);
  if (!(std::abs(dn) > kGrazing) || !std::isfinite(t)) {
    valid = false;
    return;
  }
  const Vec3d px = dpdx + dddx * t, py = dpdy + dddy * t;
  dpdx = px - dir * (dot(px, ng) / dn);
  dpdy = py - dir * (dot(py, ng) / dn);
}

void RayDifferential::bounce(const SurfaceHit& hit, const TriangleRecord& tri, const Vec3d& n, const Vec3d& wo,
                             const Vec3d& wi, bool refracted, double eta) {
  if (!valid) return;
  // The bounce's normal on wo's side; it bends with the shading normal when it is that normal.
  const double side = dot(wo, n) < 0 ? -1.0 : 1.0;
  const Vec3d nn = n * side;
  const bool shading = tri.smooth && std::abs(dot(n, hit.ns)) > 1 - 1e-9;
  const double sign = side * (dot(n, hit.ns) < 0 ? -1.0 : 1.0);
  Vec3d dndx{}, dndy{};
  if (shading) {
    const ShadingNormalChanges dn = shadingNormalChanges(tri, hit, dpdx, dpdy);
    dndx = dn.dx * sign;
    dndy = dn.dy * sign;
  }
  if (refracted && !(std::abs(dot(wi, nn)) > kGrazing)) {
    valid = false;
    return;
  }
  dddx = turned(wo, nn, wi, -dddx, dndx, refracted, eta);
  dddy = turned(wo, nn, wi, -dddy, dndy, refracted, eta);
  valid = finite(dddx) && finite(dddy) && finite(dpdx) && finite(dpdy);
}

RayDifferential cameraDifferentials(const ImageCamera& camera, const CameraRay& ray) {
  RayDifferential rd;
  if (camera.receiver()) return rd;
  rd.valid = true;
  if (camera.orthographic()) {
    rd.dpdx = camera.right() * camera.pixelMm();
    rd.dpdy = camera.up() * -camera.pixelMm();
    return rd;
  }
  // dir = d/|d| with d = −toObserver + (right·x − up·y)·angle: its change is the part of d's
  // change across dir, over |d| = 1/(dir·(−toObserver)).
  const double inverseLength = dot(ray.dir, -camera.toObserver());
  const Vec3d ddx = camera.right() * camera.pixelAngle(), ddy = camera.up() * -camera.pixelAngle();
  rd.dddx = (ddx - ray.dir * dot(ray.dir, ddx)) * inverseLength;
  rd.dddy = (ddy - ray.dir * dot(ray.dir, ddy)) * inverseLength;
  return rd;
}

ShadingNormalChanges shadingNormalChanges(const TriangleRecord& tri, const SurfaceHit& hit, const Vec3d& dpdx,
                                          const Vec3d& dpdy) {
  if (!tri.smooth) return {};
  const Vec3d v0(tri.v0), e1 = Vec3d(tri.v1) - v0, e2 = Vec3d(tri.v2) - v0;
  const double a = dot(e1, e1), b = dot(e1, e2), c = dot(e2, e2), det = a * c - b * b;
  if (!(det > 0)) return {};
  // Barycentrics (of vertices 1 and 2) of a point q − v0 in the plane, by the dual basis.
  auto barycentrics = [&](const Vec3d& q, double* b1, double* b2) {
    const double q1 = dot(q, e1), q2 = dot(q, e2);
    *b1 = (c * q1 - b * q2) / det;
    *b2 = (a * q2 - b * q1) / det;
  };
  double b1 = 0, b2 = 0;
  barycentrics(hit.p - v0, &b1, &b2);
  const Vec3d n0(tri.n0), n1(tri.n1), n2(tri.n2);
  Vec3d N = n0 + (n1 - n0) * b1 + (n2 - n0) * b2;
  // The hit's shading normal is on ng's side (surface_hit): so is N, and its change with it.
  const double side = dot(N, hit.ng) < 0 ? -1.0 : 1.0;
  N = N * side;
  const double len = length(N);
  if (!(len > 0)) return {};
  const Vec3d ns = N * (1 / len);
  auto change = [&](const Vec3d& dp) {
    double d1 = 0, d2 = 0;
    barycentrics(dp, &d1, &d2);
    const Vec3d dN = ((n1 - n0) * d1 + (n2 - n0) * d2) * side;
    return (dN - ns * dot(ns, dN)) * (1 / len);
  };
  return {change(dpdx), change(dpdy)};
}

}  // namespace lampyris
