#pragma once
// Visibility points of the camera pass and the spatial hash grid that finds them.
// A surface point holds its BSDF frame (z the shading normal on the camera's side), the
// direction to the camera in that frame, the triangle's geometric normal (a photon counts only
// on a surface facing the same way) and the radius R of its integration sphere. A volume point
// (a camera-path scattering event in a medium) holds the direction to the camera in world
// space. Throughput is the camera path's, per spectral node, divided by the pixel's samples.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "lampyris/core/frame.h"
#include "lampyris/trace/path/packed_spectrum.h"
#include "lampyris/trace/path/packed_unit_vector.h"
#include "lampyris/trace/path/spectral_nodes.h"

namespace lampyris {

// 88 bytes (152 with float vectors and throughputs): packed unit vectors and a log-coded
// throughput, since a camera pass keeps millions and every photon hit reads several.
struct VisibilityPoint {
  Vec3d p;                          // mm
  PackedUnitVector frameX, frameZ;  // BSDF frame (y = z × x); volume points: unused
  PackedUnitVector ng;              // geometric normal (surface)
  PackedUnitVector wo;              // to the camera: local (surface) or world (volume)
  PackedSpectrum throughput;
  float radius = 0;  // mm
  uint32_t pixel = 0;
  uint32_t material : 30 = 0;  // the surface's material, or the medium's dielectric
  uint32_t volume : 1 = 0;
  uint32_t last : 1 = 1;  // gathers every photon; otherwise only purely specular ones
  void setFrame(const Frame& f) {
    frameX = PackedUnitVector::pack(f.x);
    frameZ = PackedUnitVector::pack(f.z);
  }
  // The stored frame, made orthonormal again (x re-projected off z after unpacking).
  [[nodiscard]] Frame frame() const {
    Frame f;
    f.z = frameZ.unpack();
    const Vec3d x = frameX.unpack();
    f.x = normalize(x - f.z * dot(x, f.z));
    f.y = cross(f.z, f.x);
    return f;
  }
};

// Cells of about twice the median radius (visibility_points.cpp); each point is listed in every
// cell its sphere's box overlaps. Buckets in one array (counts, prefix sums, entries): built once per pass, read
// by every photon thread without locks. The lookups take the visitor as a template argument:
// they run several times per photon, an indirect call each would cost as much as the test.
class VisibilityGrid final {
 public:
  VisibilityGrid() = default;
  VisibilityGrid(const std::vector<VisibilityPoint>& points, bool volume);
  [[nodiscard]] bool empty() const { return entries_.empty(); }
  // Does any point lie on (or, for volume points, in) material m? Photon hits elsewhere skip
  // the lookup.
  [[nodiscard]] bool holds(uint32_t material) const { return material < materials_.size() && materials_[material]; }
  // Every point whose sphere contains x: f(const VisibilityPoint&).
  template <typename F>
  void forEachContaining(const Vec3d& x, F&& f) const;
  // Every point whose sphere the segment [o, o + len·dir] crosses, once each, with the chord
  // [t0, t1] of the segment inside it: f(const VisibilityPoint&, double t0, double t1).
  template <typename F>
  void forEachCrossed(const Vec3d& o, const Vec3d& dir, double len, F&& f) const;

 private:
  [[nodiscard]] size_t bucket(int64_t ix, int64_t iy, int64_t iz) const {
    const uint64_t h = (uint64_t(ix) * 73856093u) ^ (uint64_t(iy) * 19349663u) ^ (uint64_t(iz) * 83492791u);
    return size_t(h % buckets_);
  }
  void cellOf(const Vec3d& p, int64_t c[3]) const {
    for (int a = 0; a < 3; ++a) c[a] = int64_t(std::floor((p[a] - origin_[a]) * inverseCell_));
  }
  const std::vector<VisibilityPoint>* points_ = nullptr;
  Vec3d origin_;
  double cell_ = 1, inverseCell_ = 1;
  uint64_t buckets_ = 1;
  std::vector<uint32_t> start_, entries_;  // bucket b holds entries_[start_[b] .. start_[b+1])
  std::vector<bool> materials_;
};

template <typename F>
void VisibilityGrid::forEachContaining(const Vec3d& x, F&& f) const {
  if (entries_.empty()) return;
  int64_t c[3];
  cellOf(x, c);
  const size_t k = bucket(c[0], c[1], c[2]);
  uint32_t prev = UINT32_MAX;
  for (uint32_t e = start_[k]; e < start_[k + 1]; ++e) {
    const uint32_t i = entries_[e];
    if (i == prev) continue;  // the same point listed twice in a row (two cells, one bucket)
    prev = i;
    const VisibilityPoint& vp = (*points_)[i];
    const Vec3d d = x - vp.p;
    if (dot(d, d) < double(vp.radius) * double(vp.radius)) f(vp);
  }
}

template <typename F>
void VisibilityGrid::forEachCrossed(const Vec3d& o, const Vec3d& dir, double len, F&& f) const {
  if (entries_.empty() || !(len > 0) || !std::isfinite(len)) return;
  // Walk the cells the segment passes (3D DDA); a sphere is counted in the cell holding the
  // start of its chord only, so no point is counted twice.
  int64_t c[3], endCell[3];
  cellOf(o, c);
  cellOf(o + dir * len, endCell);
  int64_t step[3];
  double tNext[3], tDelta[3];
  for (int a = 0; a < 3; ++a) {
    step[a] = dir[a] > 0 ? 1 : (dir[a] < 0 ? -1 : 0);
    if (step[a] == 0) {
      tNext[a] = INFINITY;
      tDelta[a] = INFINITY;
      continue;
    }
    const double boundary = origin_[a] + double(c[a] + (step[a] > 0 ? 1 : 0)) * cell_;
    tNext[a] = (boundary - o[a]) / dir[a];
    tDelta[a] = cell_ / std::abs(dir[a]);
  }
  for (int guard = 0; guard < 1 << 20; ++guard) {
    const size_t k = bucket(c[0], c[1], c[2]);
    for (uint32_t e = start_[k]; e < start_[k + 1]; ++e) {
      if (e > start_[k] && entries_[e - 1] == entries_[e]) continue;
      const VisibilityPoint& vp = (*points_)[entries_[e]];
      const Vec3d m = o - vp.p;
      const double bq = dot(m, dir), cq = dot(m, m) - double(vp.radius) * double(vp.radius);
      const double disc = bq * bq - cq;
      if (disc <= 0) continue;
      const double sq = std::sqrt(disc);
      const double t0 = std::max(0.0, -bq - sq), t1 = std::min(len, -bq + sq);
      if (!(t1 > t0)) continue;
      int64_t entry[3];
      cellOf(o + dir * t0, entry);
      if (entry[0] != c[0] || entry[1] != c[1] || entry[2] != c[2]) continue;
      f(vp, t0, t1);
    }
    if (c[0] == endCell[0] && c[1] == endCell[1] && c[2] == endCell[2]) break;
    const int a = tNext[0] < tNext[1] ? (tNext[0] < tNext[2] ? 0 : 2) : (tNext[1] < tNext[2] ? 1 : 2);
    if (tNext[a] > len) break;
    c[a] += step[a];
    tNext[a] += tDelta[a];
  }
}

}  // namespace lampyris
