// The integration spheres of visibility points: their radius from the pixel footprint, and the
// part of a sphere that photons can reach (surface at an edge, medium near a wall).
#include <cmath>
#include <numbers>

#include "lampyris/core/sampling.h"
#include "lampyris/trace/path/camera_pass.h"

namespace lampyris {

namespace {
constexpr double kPi = std::numbers::pi;
}

double CameraTracer::insideFraction(const Vec3d& x, double radius, Rng& rng) const {
  // A randomly turned spherical Fibonacci set: the star-shaped part of the ball seen from x,
  // ∫ min(s(ω), R)³/3 dω over 4πR³/3, with s(ω) the distance to the first surface along ω.
  constexpr int kProbes = 16;
  const Frame turn = Frame::fromZ(sampleUniformSphere(rng.uniform(), rng.uniform()));
  const double spin = 2 * kPi * rng.uniform(), golden = kPi * (3 - std::sqrt(5.0));
  double sum = 0;
  for (int i = 0; i < kProbes; ++i) {
    const double z = 1 - (2 * i + 1) / double(kProbes), r = std::sqrt(1 - z * z), phi = spin + golden * i;
    const Vec3d d = turn.fromLocal({r * std::cos(phi), r * std::sin(phi), z});
    const RayHit h = embree_.intersect(Vec3f(x), Vec3f(d), float(radius));
    const double s = h.hit ? std::min(double(h.t), radius) / radius : 1.0;
    sum += s * s * s;
  }
  return sum / kProbes;
}

double CameraTracer::surfaceFraction(const SurfaceHit& hit, const Frame& f, double radius, Rng& rng) const {
  // Inside its own triangle (the common case on large flat faces) the disc is whole.
  const auto& tri = scene_.parts[hit.part].triangles[hit.triangle];
  const auto& verts = embree_.vertices(hit.part);
  double nearestEdge = INFINITY;
  for (int e = 0; e < 3; ++e) {
    const Vec3d a(verts[tri[size_t(e)]]), b(verts[tri[size_t((e + 1) % 3)]]);
    nearestEdge = std::min(nearestEdge, length(cross(b - a, hit.p - a)) / std::max(length(b - a), 1e-30));
  }
  if (nearestEdge >= radius) return 1.0;
  // A point of the disc is surface when looked for from above it finds a surface facing as this
  // one does, within the sphere (the photon gather's own test).
  auto onSurface = [&](double r, double phi) {
    const Vec3d above = hit.p + f.x * (r * std::cos(phi)) + f.y * (r * std::sin(phi)) + f.z * radius;
    const RayHit h = embree_.intersect(Vec3f(above), Vec3f(-f.z), float(2 * radius));
    if (!h.hit) return false;
    const SurfaceHit there = makeSurfaceHit(scene_, embree_, h);
    const Vec3d d = there.p - hit.p;
    return dot(there.ng, hit.ng) >= 0.5 && dot(d, d) < radius * radius;
  };
  const double spin = 2 * kPi * rng.uniform();
  // On a finely meshed face: six points near the rim, all surface, stand for the whole disc
  // (an edge slipping between two of them cuts off at most 3% of it).
  bool whole = true;
  for (int i = 0; i < 6 && whole; ++i) whole = onSurface(0.95 * radius, spin + kPi / 3 * i);
  if (whole) return 1.0;
  // At an edge: a randomly turned Vogel spiral of points over the disc.
  constexpr int kProbes = 16;
  const double golden = kPi * (3 - std::sqrt(5.0));
  int found = 0;
  for (int i = 0; i < kProbes; ++i) found += onSurface(radius * std::sqrt((i + 0.5) / kProbes), spin + golden * i);
  return std::max(found, 1) / double(kProbes);
}

double integrationRadius(double footprintMm, double cosTheta) {
  const double c = std::max(0.1, std::abs(cosTheta));
  return footprintMm / std::sqrt(kPi * c);
}

}  // namespace lampyris
