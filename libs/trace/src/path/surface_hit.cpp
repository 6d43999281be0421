#include "lampyris/trace/path/surface_hit.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace lampyris {

namespace {
// The float next to f toward +∞ (up) or −∞: std::nextafter inline, for finite f (the libm call
// showed in the tracer's profile). Branch-free but for zero: the direction is random per hit.
float nextFloat(float f, bool up) {
  const auto bits = std::bit_cast<uint32_t>(f);
  const float next = std::bit_cast<float>((f > 0) == up ? bits + 1 : bits - 1);
  const float smallest = std::numeric_limits<float>::denorm_min();
  return f == 0 ? (up ? smallest : -smallest) : next;
}

// Moves p, at barycentrics b of `tri`, perpendicular to each edge it is closer to than that
// edge's margin, until it is that far inside (within the plane; rare: only hits within a few
// error bounds of an edge get here).
Vec3d keepClearOfEdges(Vec3d p, const double (&b)[3], const TriangleRecord& tri) {
  const Vec3d v[3] = {Vec3d(tri.v0), Vec3d(tri.v1), Vec3d(tri.v2)};
  const double twiceArea = length(cross(v[1] - v[0], v[2] - v[0]));
  for (int i = 0; i < 3; ++i) {
    if (!(b[i] < double(tri.margin[i]))) continue;
    const Vec3d a = v[(i + 1) % 3], edge = v[(i + 2) % 3] - a;
    const double edgeLength = length(edge);
    if (!(edgeLength > 0) || !(twiceArea > 0)) continue;
    Vec3d inward = cross(tri.ng, edge) * (1 / edgeLength);
    if (dot(inward, v[i] - a) < 0) inward = -inward;
    const double altitude = twiceArea / edgeLength;  // distance from vertex i to this edge
    p += inward * ((double(tri.margin[i]) - b[i]) * altitude);
  }
  return p;
}
}  // namespace

SurfaceHit makeSurfaceHit(const Scene&, const EmbreeScene& embree, const RayHit& h) {
  const TriangleRecord& tri = embree.triangle(h.part, h.triangle);
  // Embree's float barycentrics can put the point just outside its triangle (7e-7 mm past a
  // box's edge was seen, and the reflected ray left the closed box): clamp them into it, then
  // keep it its margin inside every edge (TriangleRecord::margin).
  const double u = std::clamp(double(h.u), 0.0, 1.0), v = std::clamp(double(h.v), 0.0, 1.0 - u);
  const double b[3] = {1 - u - v, u, v};
  const double b0 = b[0], b1 = b[1], b2 = b[2];
  SurfaceHit s;
  s.part = h.part;
  s.triangle = h.triangle;
  s.material = tri.material;
  s.p = Vec3d(tri.v0) * b0 + Vec3d(tri.v1) * b1 + Vec3d(tri.v2) * b2;
  if (b0 < double(tri.margin[0]) || b1 < double(tri.margin[1]) || b2 < double(tri.margin[2]))
    s.p = keepClearOfEdges(s.p, b, tri);
  s.pErrorMm = tri.errorMm;
  s.ng = tri.ng;
  if (tri.smooth) {
    const Vec3d n = Vec3d(tri.n0) * b0 + Vec3d(tri.n1) * b1 + Vec3d(tri.n2) * b2;
    const double len = length(n);
    s.ns = len > 0 ? n * (1 / len) : s.ng;
    if (dot(s.ns, s.ng) < 0) s.ns = -s.ns;  // CAD normals on the side the winding says
  } else {
    s.ns = s.ng;
  }
  return s;
}

Vec3f spawnOrigin(const SurfaceHit& h, const Vec3d& dir) {
  const double e = h.pErrorMm;
  const double d = std::abs(h.ng.x) * e + std::abs(h.ng.y) * e + std::abs(h.ng.z) * e;
  const Vec3d offset = h.ng * (dot(dir, h.ng) < 0 ? -d : d);
  const Vec3d po = h.p + offset;
  // Round away from the surface so the float origin stays on the offset side. Selects, not
  // branches: the rounding goes either way at random, so a branch would mispredict half the time.
  Vec3f o(po);
  for (int i = 0; i < 3; ++i) {
    const bool up = offset[i] > 0;
    const bool shortOfOffset = up ? double(o[i]) < po[i] : offset[i] < 0 && double(o[i]) > po[i];
    const float away = nextFloat(o[i], up);
    o[i] = shortOfOffset ? away : o[i];
  }
  return o;
}

}  // namespace lampyris
