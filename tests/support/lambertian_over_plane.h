#pragma once
// A point Lambertian source facing a plane at height h: its illuminance is E = I₀ cos⁴θ / h²
// (I₀ = Φ/π), and the share of its flux on an axis-aligned rectangle of the plane is the
// point-to-rectangle view factor, in closed form (summed by inclusion–exclusion over corners).
#include <cmath>
#include <numbers>

namespace lampyris::testing {

// Share of the flux on [0, x]×[0, y] of the plane, the source above the origin; signed for
// negative x or y.
inline double cornerShare(double x, double y, double h) {
  const double a = std::abs(x) / h, b = std::abs(y) / h;
  const double sa = std::sqrt(1 + a * a), sb = std::sqrt(1 + b * b);
  const double f = (a / sa * std::atan(b / sa) + b / sb * std::atan(a / sb)) / (2 * std::numbers::pi);
  return (x < 0 ? -1 : 1) * (y < 0 ? -1 : 1) * f;
}

// Share of the flux on [x0, x1]×[y0, y1].
inline double rectangleShare(double x0, double x1, double y0, double y1, double h) {
  return cornerShare(x1, y1, h) - cornerShare(x0, y1, h) - cornerShare(x1, y0, h) + cornerShare(x0, y0, h);
}

// The same by a midpoint sum of E/Φ = cos⁴θ/(π h²) over n × n points (an independent check).
inline double rectangleShareNumeric(double x0, double x1, double y0, double y1, double h, int n) {
  double sum = 0;
  const double dx = (x1 - x0) / n, dy = (y1 - y0) / n;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double x = x0 + (i + 0.5) * dx, y = y0 + (j + 0.5) * dy, c2 = h * h / (h * h + x * x + y * y);
      sum += c2 * c2 / (std::numbers::pi * h * h) * dx * dy;
    }
  return sum;
}

}  // namespace lampyris::testing
