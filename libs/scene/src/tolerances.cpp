#include "lampyris/scene/tolerances.h"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace lampyris {

namespace {

// Index of the bin u ∈ [0, 1) falls in, by cumulative share, and u rescaled to [0, 1) inside it.
template <typename Bins>
size_t pickBin(const Bins& bins, double& u) {
  double below = 0;
  for (size_t i = 0; i + 1 < bins.size(); ++i) {
    if (u < below + bins[i].share) {
      u = (u - below) / bins[i].share;
      return i;
    }
    below += bins[i].share;
  }
  u = std::min(1.0, (u - below) / bins.back().share);
  return bins.size() - 1;
}

// Uniform in the triangle (a, b, c) from u, v ∈ [0, 1) (the square-root warp).
std::array<double, 2> inTriangle(const std::array<double, 2>& a, const std::array<double, 2>& b,
                                 const std::array<double, 2>& c, double u, double v) {
  const double r = std::sqrt(u);
  const double wa = 1 - r, wb = r * (1 - v), wc = r * v;
  return {wa * a[0] + wb * b[0] + wc * c[0], wa * a[1] + wb * b[1] + wc * c[1]};
}

double triangleArea(const std::array<double, 2>& a, const std::array<double, 2>& b, const std::array<double, 2>& c) {
  return 0.5 * std::abs((b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]));
}

}  // namespace

double ScalarTolerance::draw(double u1, double u2) const {
  switch (kind) {
    case Kind::Uniform:
      return lo + (hi - lo) * u2;
    case Kind::Normal: {
      const double r = std::sqrt(-2 * std::log(1 - u1));  // 1 − u1 ∈ (0, 1]
      return mean + sigma * r * std::cos(2 * std::numbers::pi * u2);
    }
    case Kind::Bins: {
      const Bin& b = bins[pickBin(bins, u1)];
      return b.lo + (b.hi - b.lo) * u2;
    }
  }
  return lo;
}

std::string ScalarTolerance::toString() const {
  char buf[96];
  switch (kind) {
    case Kind::Uniform:
      std::snprintf(buf, sizeof buf, "uniform [%g, %g]", lo, hi);
      return buf;
    case Kind::Normal:
      std::snprintf(buf, sizeof buf, "normal (mean %g, sigma %g)", mean, sigma);
      return buf;
    case Kind::Bins:
      break;
  }
  std::string s = "bins";
  for (const Bin& b : bins) {
    std::snprintf(buf, sizeof buf, " [%g, %g] %g", b.lo, b.hi, b.share);
    s += buf;
  }
  return s;
}

double quadArea(const ChromaticityTolerance::Quad& q) {
  return triangleArea(q[0], q[1], q[2]) + triangleArea(q[0], q[2], q[3]);
}

// A convex quad is two triangles sharing the diagonal 0–2; the triangle is chosen by area.
std::array<double, 2> ChromaticityTolerance::draw(double u1, double u2, double u3) const {
  const Quad& q = bins[pickBin(bins, u1)].quad;
  const double first = triangleArea(q[0], q[1], q[2]), total = first + triangleArea(q[0], q[2], q[3]);
  if (u2 * total < first) return inTriangle(q[0], q[1], q[2], u2 * total / first, u3);
  return inTriangle(q[0], q[2], q[3], (u2 * total - first) / (total - first), u3);
}

}  // namespace lampyris
