#include "lampyris/trace/path/visibility_points.h"

#include <algorithm>
#include <cmath>

namespace lampyris {

namespace {

// Cells of twice the median radius, so that a photon's lookup tests about the points that can
// hold it even when a few radii are far larger (footprints magnified by curved optics, grazing
// views); grown while the points' boxes would fill more than kEntriesPerPoint cells each on
// average, and never under a sixteenth of the largest diameter (no point in more than 33³ cells).
constexpr double kEntriesPerPoint = 12;

double cellSide(const std::vector<VisibilityPoint>& points, const std::vector<uint32_t>& chosen, double maxR) {
  std::vector<float> r(chosen.size());
  for (size_t i = 0; i < chosen.size(); ++i) r[i] = points[chosen[i]].radius;
  std::nth_element(r.begin(), r.begin() + ptrdiff_t(r.size() / 2), r.end());
  double cell = std::max(2 * double(r[r.size() / 2]), maxR / 8);
  for (;;) {
    double entries = 0;
    for (float ri : r) entries += std::pow(std::floor(2 * double(ri) / cell) + 2, 3);
    if (entries <= kEntriesPerPoint * double(r.size()) || cell >= 2 * maxR) return std::min(cell, 2 * maxR);
    cell *= 1.5;
  }
}

}  // namespace

VisibilityGrid::VisibilityGrid(const std::vector<VisibilityPoint>& points, bool volume) : points_(&points) {
  std::vector<uint32_t> chosen;
  Bounds3d b;
  double maxR = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    if (points[i].volume != volume) continue;
    chosen.push_back(uint32_t(i));
    b.extend(points[i].p);
    maxR = std::max(maxR, double(points[i].radius));
  }
  if (chosen.empty() || !(maxR > 0)) return;
  cell_ = cellSide(points, chosen, maxR);
  inverseCell_ = 1 / cell_;
  origin_ = b.lo - Vec3d{maxR, maxR, maxR};
  const size_t buckets = std::max<size_t>(1024, chosen.size() * 2);
  buckets_ = buckets;
  start_.assign(buckets + 1, 0);
  for (uint32_t i : chosen) {
    if (points[i].material >= materials_.size()) materials_.resize(points[i].material + 1, false);
    materials_[points[i].material] = true;
  }
  auto forCells = [&](const VisibilityPoint& vp, auto&& fn) {
    const double r = vp.radius;
    int64_t lo[3], hi[3];
    cellOf(vp.p - Vec3d{r, r, r}, lo);
    cellOf(vp.p + Vec3d{r, r, r}, hi);
    for (int64_t x = lo[0]; x <= hi[0]; ++x)
      for (int64_t y = lo[1]; y <= hi[1]; ++y)
        for (int64_t z = lo[2]; z <= hi[2]; ++z) fn(bucket(x, y, z));
  };
  for (uint32_t i : chosen) forCells(points[i], [&](size_t k) { ++start_[k + 1]; });
  for (size_t k = 0; k < buckets; ++k) start_[k + 1] += start_[k];
  entries_.resize(start_.back());
  std::vector<uint32_t> fill(start_.begin(), start_.end() - 1);
  for (uint32_t i : chosen)
    forCells(points[i], [&](size_t k) {
      // A point whose box covers two cells of one bucket is listed once per cell: harmless,
      // forEach* skip repeats by testing the cell of the query.
      entries_[fill[k]++] = i;
    });
}

}  // namespace lampyris
