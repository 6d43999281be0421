// Stress: degenerate and sliver triangles. An OBJ mirror made of 4000 needle sectors
// with zero-area and repeated-vertex triangles among them must reflect like a whole disk (no
// NaN, no crash, nothing through it, flux conserved); and the ray leaving a surface
// (spawnOrigin) must never hit its own triangle again, for random points of random triangles —
// needles included — at scales from 1 µm to 100 m, in directions down to 10⁻⁵ rad off the plane.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "lampyris/core/sampling.h"
#include "walk_harness.h"

namespace lampyris {

namespace {

constexpr double kPi = std::numbers::pi;

std::string objVertex(const Vec3d& p) {
  char b[128];
  std::snprintf(b, sizeof b, "v %.17g %.17g %.17g\n", p.x, p.y, p.z);
  return b;
}

// A disk of radius r in the plane z = h cut into `sectors` needles from the centre (aspect
// ratio r / (2πr/sectors) ≈ 640), and between them zero-area triangles (three points on one
// ray from the centre) and triangles with a repeated vertex.
std::string needleDiskObj(double r, double h, int sectors) {
  std::string obj = objVertex({0, 0, h});
  for (int k = 0; k < sectors; ++k) {
    const double a = 2 * kPi * k / sectors;
    obj += objVertex({r * std::cos(a), r * std::sin(a), h});
    obj += objVertex({0.5 * r * std::cos(a), 0.5 * r * std::sin(a), h});  // on the same ray
  }
  for (int k = 0; k < sectors; ++k) {
    const int rim = 2 + 2 * k, mid = 3 + 2 * k, next = 2 + 2 * ((k + 1) % sectors);
    obj += "f 1 " + std::to_string(rim) + " " + std::to_string(next) + "\n";  // the needle
    obj += "f 1 " + std::to_string(mid) + " " + std::to_string(rim) + "\n";   // zero area
    obj +=
        "f " + std::to_string(rim) + " " + std::to_string(rim) + " " + std::to_string(next) + "\n";  // repeated vertex
  }
  return obj;
}

}  // namespace

TEST(StressSlivers, NeedleAndZeroAreaTrianglesReflectLikeAWholeDisk) {
  const auto dir = testing::testDir("stress_slivers_disk");
  const double r = 50, h = 2;
  const int sectors = 4000;
  testing::writeText(dir / "needles.obj", needleDiskObj(r, h, sectors));
  const std::string yaml =
      "version: 1\ngeometry:\n  - {mesh: needles.obj, material: perfect}\n"
      "materials:\n  perfect: {type: mirror, reflectance: 1.0}\n"
      "sources:\n  - {name: led, position: [0, 0, 0], axis: [0, 0, 1], emitter_mm: [0.001, 0.001], flux_lm: 1, "
      "distribution: lambertian,\n"
      "     spectrum: {peak_nm: 550, fwhm_nm: 20}}\n"
      "detectors:\n  intensity: {axis: [0, 0, -1], up: [0, 1, 0], h_deg: [-175, 175, 10], v_deg: [-85, 85, 10]}\n";
  const auto s = testing::loadInline(dir, yaml);
  ASSERT_TRUE(s.embree);
  // Photon by photon: a ray toward the disk (inside the inscribed polygon, 1e-6 off the
  // spokes' edges) reflects once; one past the rim goes on up.
  const long n = 100000;
  long through = 0, wrong = 0, nonFinite = 0;
  double escaped = 0;
  const double inscribed = r * std::cos(kPi / sectors) * (1 - 1e-6);
  for (long i = 0; i < n; ++i) {
    Rng rng(6, 6, uint64_t(i));
    const double u1 = rng.uniform(), u2 = rng.uniform();
    const Vec3d d = sampleCosineHemisphere(u1, u2);
    const auto rec = testing::walkOne(s, uint64_t(i), Vec3d{0, 0, 0}, d, 100);
    nonFinite += rec.nonFinite;
    escaped += rec.escaped;
    const Vec3d at = d * (h / d.z);
    const bool onDisk = std::hypot(at.x, at.y) < inscribed;
    if (onDisk && rec.escapeDir.z > 0) ++through;
    if (onDisk && (rec.surfaces != 1 || !(dot(rec.escapeDir, Vec3d{d.x, d.y, -d.z}) > 1 - 1e-12))) ++wrong;
  }
  EXPECT_EQ(nonFinite, 0) << "a hit on a zero-area triangle has no normal";
  EXPECT_EQ(through, 0) << "light through the needles";
  EXPECT_EQ(wrong, 0);
  EXPECT_NEAR(escaped, double(n), 1e-9 * double(n));
  // And through the whole far-field pipeline: every bin finite, the flux all accounted for.
  const auto run = testing::traceScene(dir, yaml, 100000, 2);
  for (double y : run.grid.Y) ASSERT_TRUE(std::isfinite(y));
  const EnergyBalance& e = run.summary.energy;
  EXPECT_NEAR(e.escaped, e.emitted, 1e-9 * e.emitted);
  EXPECT_EQ(e.leaked + e.bounceLimit + e.absorbed, 0.0);
}

// spawnOrigin on its own: random triangles (a third of them needles of aspect 10⁵) at random
// places, a random point on each, and directions leaving it at every angle down to 10⁻⁵ rad
// off its plane, to either side. The first hit of the offset ray must never be that triangle.
TEST(StressSlivers, SpawnedRaysNeverHitTheirOwnTriangleAtAnyScale) {
  const auto dir = testing::testDir("stress_slivers_spawn");
  const int triangles = 1500;
  long rays = 0;
  for (double scale : {1e-3, 1.0, 1e3, 1e5}) {  // triangle sizes 1 µm … 100 m (in mm)
    std::string obj;
    for (int k = 0; k < triangles; ++k) {
      Rng rng(11, uint64_t(scale * 1e3), uint64_t(k));
      auto u = [&] { return 2 * rng.uniform() - 1; };
      const Vec3d at = Vec3d{u(), u(), u()} * (200 * scale);  // far from the origin, up to 200 sizes
      const Vec3d e1 = normalize(Vec3d{u(), u(), u()}), e2 = normalize(cross(e1, Vec3d{u(), u(), u()}));
      const Vec3d a = at, b = at + e1 * scale;
      const Vec3d c = k % 3 == 0 ? at + e1 * (0.5 * scale) + e2 * (1e-5 * scale)  // needle
                                 : at + e1 * (scale * rng.uniform()) + e2 * (scale * (0.2 + rng.uniform()));
      obj += objVertex(a) + objVertex(b) + objVertex(c);
      obj +=
          "f " + std::to_string(3 * k + 1) + " " + std::to_string(3 * k + 2) + " " + std::to_string(3 * k + 3) + "\n";
    }
    testing::writeText(dir / "random.obj", obj);
    const auto s = testing::loadInline(
        dir,
        "version: 1\ngeometry:\n  - {mesh: random.obj, material: m}\n"
        "materials:\n  m: {type: mirror, reflectance: 1.0}\n"
        "sources:\n  - {name: led, position: [0, 0, 0], axis: [0, 0, 1], emitter_mm: [1, 1], flux_lm: 1, distribution: "
        "lambertian,\n"
        "     spectrum: {peak_nm: 550, fwhm_nm: 20}}\n"
        "detectors:\n  intensity: {axis: [0, 0, 1], up: [0, 1, 0], h_deg: [0, 0, 180], v_deg: [0, 0, 180]}\n");
    ASSERT_TRUE(s.embree) << "scale " << scale;
    ASSERT_EQ(s.scene.parts.size(), 1u);
    long selfHits = 0, nonFinite = 0;
    const Part& part = s.scene.parts[0];
    for (uint32_t t = 0; t < part.triangles.size(); ++t) {
      Rng rng(12, uint64_t(scale * 1e3), t);
      for (int j = 0; j < 12; ++j) {
        double b1 = rng.uniform(), b2 = rng.uniform();
        if (b1 + b2 > 1) {
          b1 = 1 - b1;
          b2 = 1 - b2;
        }
        RayHit h;
        h.hit = true;
        h.part = 0;
        h.triangle = t;
        h.u = b1;
        h.v = b2;
        const SurfaceHit sh = makeSurfaceHit(s.scene, *s.embree, h);
        if (!isFinite(sh.ng)) continue;  // a needle below float resolution has no plane to leave
        // Tangent direction plus a little of the normal: 10⁻¹ … 10⁻⁵ rad off the plane, either side.
        const Frame f = Frame::fromZ(sh.ng);
        const double phi = 2 * kPi * rng.uniform();
        const double off = std::pow(10.0, -1 - 4 * rng.uniform()) * (j % 2 == 0 ? 1 : -1);
        const Vec3d d = normalize(f.fromLocal({std::cos(phi), std::sin(phi), off}));
        const Vec3f o = spawnOrigin(sh, d);
        nonFinite += !isFinite(o);
        const RayHit next = s.embree->intersect(o, Vec3f(d));
        ++rays;
        if (next.hit && next.part == 0 && next.triangle == t) {
          ++selfHits;
          if (selfHits <= 3)
            ADD_FAILURE() << "scale " << scale << ", triangle " << t << ": re-hit at t = " << next.t << " leaving "
                          << off << " rad off the plane";
        }
      }
    }
    EXPECT_EQ(selfHits, 0) << "scale " << scale;
    EXPECT_EQ(nonFinite, 0) << "scale " << scale;
  }
  EXPECT_GT(rays, 4 * triangles * 10);
}

}  // namespace lampyris
