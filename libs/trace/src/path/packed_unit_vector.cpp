#include "lampyris/trace/path/packed_unit_vector.h"

#include <algorithm>

namespace lampyris {

namespace {
constexpr double kScale = 32767;
double signOf(double x) { return x < 0 ? -1.0 : 1.0; }
}  // namespace

Vec3d PackedUnitVector::decode(int16_t u, int16_t v) {
  double x = double(u) / kScale, y = double(v) / kScale;
  const double z = 1 - std::abs(x) - std::abs(y);
  if (z < 0) {
    const double fx = (1 - std::abs(y)) * signOf(x), fy = (1 - std::abs(x)) * signOf(y);
    x = fx;
    y = fy;
  }
  return normalize(Vec3d{x, y, z});
}

PackedUnitVector PackedUnitVector::pack(const Vec3d& n) {
  const double l1 = std::abs(n.x) + std::abs(n.y) + std::abs(n.z);
  double x = n.x / l1, y = n.y / l1;
  if (n.z < 0) {
    const double fx = (1 - std::abs(y)) * signOf(x), fy = (1 - std::abs(x)) * signOf(y);
    x = fx;
    y = fy;
  }
  PackedUnitVector best;
  double bestDot = -2;
  for (double cu : {std::floor(x * kScale), std::ceil(x * kScale)})
    for (double cv : {std::floor(y * kScale), std::ceil(y * kScale)}) {
      const auto u = int16_t(std::clamp(cu, -kScale, kScale)), v = int16_t(std::clamp(cv, -kScale, kScale));
      const double d = dot(decode(u, v), n);
      if (d > bestDot) {
        bestDot = d;
        best.u_ = u;
        best.v_ = v;
      }
    }
  return best;
}

}  // namespace lampyris
