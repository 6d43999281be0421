#pragma once
// The one place that includes Embree: a device with its error callback, one triangle geometry
// per part (float vertices), a committed scene, and the table from geomID to part. Geometry is
// traced in single precision; everything around it is double.
#include <memory>
#include <string>
#include <vector>

#include "lampyris/core/error.h"
#include "lampyris/scene/scene.h"

namespace lampyris {

struct RayHit {
  double t = 0;
  uint32_t part = 0, triangle = 0;
  double u = 0, v = 0;  // Embree barycentrics: p = (1−u−v)·v0 + u·v1 + v·v2
  bool hit = false;
};

// What a hit needs of its triangle, in one 128-byte record per triangle (two adjacent cache
// lines, which the L2 prefetcher fetches as a pair): the hit reads nothing else. Separate
// arrays for the index, vertices, material and normals cost a cache miss each, a quarter of
// the tracer's time on a 10⁵-triangle mesh; the geometric normal and the error bound are
// computed once here instead of at every hit.
struct alignas(128) TriangleRecord {
  Vec3f v0, v1, v2;             // float vertices exactly as Embree sees them
  uint32_t material = 0;        // index into Scene::materials
  Vec3d ng;                     // unit geometric normal by the winding (double, from the floats)
  float errorMm = 0;            // bound on a hit point's float error, per component (surface_hit)
  float margin[3] = {0, 0, 0};  // hits with barycentric b_i below it are moved inside edge i (surface_hit)
  bool smooth = false;          // has shading normals n0..n2; otherwise flat (ns = ng)
  Vec3f n0, n1, n2;             // the part's unit shading normals at the three vertices
};
static_assert(sizeof(TriangleRecord) == 128);

class EmbreeScene final {
 public:
  static Result<std::unique_ptr<EmbreeScene>> build(const Scene& scene);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  // Closest hit along origin + t·dir, t in (0, tMax). A NaN or infinite ray misses.
  [[nodiscard]] RayHit intersect(const Vec3f& origin, const Vec3f& dir, float tMax = INFINITY) const;
  // True when anything lies on the open segment (shadow rays).
  [[nodiscard]] bool occluded(const Vec3f& origin, const Vec3f& dir, float tMax) const;
  // Rays this thread has cast so far (intersect and occluded, every scene): a deterministic
  // measure of a task's cost, read before and after it (the image pilot's, photon_balance.h).
  [[nodiscard]] static long raysCastOnThisThread();

  // Float vertices exactly as Embree sees them.
  [[nodiscard]] const std::vector<Vec3f>& vertices(uint32_t part) const { return vertices_[part]; }
  [[nodiscard]] const TriangleRecord& triangle(uint32_t part, uint32_t tri) const { return triangles_[part][tri]; }
  [[nodiscard]] size_t triangleCount() const;
  [[nodiscard]] static std::string embreeVersion();

  struct Impl;

 private:
  EmbreeScene() = default;
  std::unique_ptr<Impl> impl_;
  std::vector<std::vector<Vec3f>> vertices_;
  std::vector<std::vector<TriangleRecord>> triangles_;
};

}  // namespace lampyris
