#include "lampyris/bsdf/microfacet.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "lampyris/bsdf/analytic.h"

namespace lampyris {

Vec3d sampleGgxVisibleNormal(const Vec3d& w, double alpha, double u1, double u2) {
  // Stretch to the hemisphere configuration, sample the projected disk, unstretch.
  Vec3d vh = normalize(Vec3d{alpha * w.x, alpha * w.y, w.z});
  if (vh.z < 0) vh = -vh;
  const double lensq = vh.x * vh.x + vh.y * vh.y;
  const Vec3d t1 = lensq > 0 ? Vec3d{-vh.y, vh.x, 0} / std::sqrt(lensq) : Vec3d{1, 0, 0};
  const Vec3d t2 = cross(vh, t1);
  const double r = std::sqrt(u1), phi = 2 * std::numbers::pi * u2;
  const double p1 = r * std::cos(phi);
  const double s = 0.5 * (1 + vh.z);
  const double p2 = (1 - s) * std::sqrt(std::max(0.0, 1 - p1 * p1)) + s * r * std::sin(phi);
  const Vec3d nh = t1 * p1 + t2 * p2 + vh * std::sqrt(std::max(0.0, 1 - p1 * p1 - p2 * p2));
  return normalize(Vec3d{alpha * nh.x, alpha * nh.y, std::max(1e-12, nh.z)});
}

double ggxVisibleNormalPdf(const Vec3d& w, const Vec3d& h, double alpha) {
  const double cosW = std::abs(w.z);
  // The sampler turns w to the upper side; a normal facing away from it is never drawn.
  const double cosWH = w.z < 0 ? -dot(w, h) : dot(w, h);
  if (cosW == 0 || h.z <= 0 || cosWH <= 0) return 0;
  return analytic::ggxG1(alpha, cosW) * cosWH * analytic::ggxD(alpha, h.z) / cosW;
}

}  // namespace lampyris
