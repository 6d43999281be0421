#pragma once
// What the tracer knows at a ray–surface hit, and how it leaves again. The hit point is rebuilt
// from the barycentrics on the float triangle Embree traced, with a bound on its error; a new
// ray starts just past that bound along the geometric normal (pbrt-v4's OffsetRayOrigin), so
// the offset scales with the coordinates, never a fixed epsilon in scene units.
#include "lampyris/scene/scene.h"
#include "lampyris/trace/path/embree_scene.h"

namespace lampyris {

struct SurfaceHit {
  Vec3d p;              // hit point
  double pErrorMm = 0;  // |error| bound of each component of p as a float ray origin would see it
  Vec3d ng;             // unit geometric normal, by the triangle's winding (outward for solids)
  Vec3d ns;             // unit shading normal (interpolated CAD/analytic normals), on ng's side
  uint32_t part = 0, triangle = 0, material = 0;
};

SurfaceHit makeSurfaceHit(const Scene& scene, const EmbreeScene& embree, const RayHit& hit);

// Origin for a ray leaving the surface in direction `dir` (on either side).
Vec3f spawnOrigin(const SurfaceHit& hit, const Vec3d& dir);

}  // namespace lampyris
