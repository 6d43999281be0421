// Stress: hits at a closed solid's edges and corners. Embree's float barycentrics can place a
// hit point just outside its triangle (7e-7 mm past a box edge was seen; the reflected photon
// then started above the adjacent face and left the closed box). Every ray spawned from a hit
// on a box face, even one whose barycentrics lie up to 1e-6 outside the triangle, must start
// strictly inside the box, for any direction into it: the box's own planes are the independent
// answer.
#include <gtest/gtest.h>

#include "lampyris/core/rng.h"
#include "lampyris/core/sampling.h"
#include "lampyris/trace/path/surface_hit.h"
#include "walk_harness.h"

namespace lampyris {

TEST(StressSpawn, RaysLeavingEdgesAndCornersOfAClosedBoxStartInsideIt) {
  const Vec3d lo{-7, -5, -3}, hi{6, 4, 9};
  const auto s = testing::loadInline(
      testing::testDir("stress_spawn_edges"),
      "version: 1\ngeometry:\n  - {name: shell, shape: {type: box, min: [-7, -5, -3], max: [6, 4, 9]}, material: m}\n"
      "materials:\n  m: {type: mirror, reflectance: 1.0}\n"
      "sources:\n  - {name: led, position: [0, 0, 0], axis: [0, 0, 1], emitter_mm: [1, 1], flux_lm: 1, distribution: "
      "lambertian,\n     spectrum: {peak_nm: 550, fwhm_nm: 30}}\n");
  ASSERT_TRUE(s.embree);
  Rng rng(5, 0, 0);
  long outside = 0, tried = 0;
  for (uint32_t tri = 0; tri < s.embree->triangleCount(); ++tri) {
    for (int k = 0; k < 20000; ++k) {
      // Barycentrics on or beside an edge or a corner, up to 1e-6 outside the triangle.
      const double jitter = 1e-6 * (2 * rng.uniform() - 1);
      double u = rng.uniform(), v = rng.uniform();
      switch (k % 4) {
        case 0:
          v = jitter;
          break;  // edge v0–v1
        case 1:
          u = jitter;
          break;  // edge v0–v2
        case 2:
          v = 1 - u + jitter;
          break;  // edge v1–v2
        default:
          u = jitter;
          v = 1e-6 * rng.uniform();
          break;  // corner v0
      }
      RayHit h;
      h.hit = true;
      h.part = 0;
      h.triangle = tri;
      h.u = float(u);
      h.v = float(v);
      const SurfaceHit hit = makeSurfaceHit(s.scene, *s.embree, h);
      // A direction into the box (the faces' normals point out).
      Vec3d dir = sampleUniformSphere(rng.uniform(), rng.uniform());
      if (dot(dir, hit.ng) > 0) dir = -dir;
      const Vec3d o(spawnOrigin(hit, dir));
      ++tried;
      const bool inside = o.x > lo.x && o.x < hi.x && o.y > lo.y && o.y < hi.y && o.z > lo.z && o.z < hi.z;
      if (!inside && ++outside <= 3)
        ADD_FAILURE() << "triangle " << tri << " b = (" << u << ", " << v << "): origin " << o.toString()
                      << " is outside the box";
    }
  }
  EXPECT_EQ(outside, 0) << "of " << tried << " spawned rays";
}

}  // namespace lampyris
