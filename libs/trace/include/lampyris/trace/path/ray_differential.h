#pragma once
// A camera ray's differentials (Igehy 1999, as pbrt's RayDifferential): how its origin and
// direction change from one pixel to the next along the image's x and y. They are carried to
// each hit (on the hit's tangent plane) and through mirror reflections and dielectric
// refractions, with the change of the shading normal across the pixel's footprint (from the
// triangle's vertex normals; flat facets do not bend it), so that at the first diffuse surface a
// path meets through mirrors and lenses, dpdx × dpdy is the pixel's footprint there: magnified
// or shrunk by curved optics, where the path length alone would not know.
#include "lampyris/core/vec.h"
#include "lampyris/trace/images/image_camera.h"
#include "lampyris/trace/path/embree_scene.h"
#include "lampyris/trace/path/surface_hit.h"

namespace lampyris {

struct RayDifferential {
  Vec3d dpdx, dpdy;  // the origin's change, mm per pixel
  Vec3d dddx, dddy;  // the unit direction's change, per pixel
  bool valid = false;

  // Moves the differentials along the ray `dir` to its hit at distance t on the plane through it
  // of normal ng: dpdx, dpdy then lie in that plane. Invalid when the ray runs within the plane.
  void transfer(const Vec3d& dir, double t, const Vec3d& ng);
  // After a specular bounce at `hit` (the differentials transferred there) from wo (unit, away
  // from the surface) into wi about the normal n the bounce used: a mirror reflection, or, with
  // `refracted`, a refraction whose ratio of indices is eta = n_transmitted / n_incident.
  void bounce(const SurfaceHit& hit, const TriangleRecord& tri, const Vec3d& n, const Vec3d& wo, const Vec3d& wi,
              bool refracted, double eta);
  // The footprint's area on the plane the differentials were transferred to, mm².
  [[nodiscard]] double footprintAreaMm2() const { return length(cross(dpdx, dpdy)); }
};

// The differentials of a camera's ray: an orthographic image's origins move a pixel, a
// perspective one's directions turn by a pixel's angle. Invalid for a receiver's paths (each
// sees a hemisphere: no pixel footprint to follow).
RayDifferential cameraDifferentials(const ImageCamera& camera, const CameraRay& ray);

// The change of a hit's unit shading normal for the displacements dpdx and dpdy in its
// triangle's plane, from the vertex normals (zero on a flat triangle): the triangle's set-up
// done once for both.
struct ShadingNormalChanges {
  Vec3d dx, dy;
};
ShadingNormalChanges shadingNormalChanges(const TriangleRecord& tri, const SurfaceHit& hit, const Vec3d& dpdx,
                                          const Vec3d& dpdy);

}  // namespace lampyris
