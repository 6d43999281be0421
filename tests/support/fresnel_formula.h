#pragma once
// The unpolarised Fresnel reflectance from air into a dielectric of index n at incidence θ,
// R = (Rs + Rp)/2, written out independently of the tracer's for tests to check it against.
#include <cmath>
#include <numbers>

namespace lampyris::testing {

inline double unpolarisedFresnel(double thetaDeg, double n) {
  const double a = thetaDeg * std::numbers::pi / 180;
  const double ci = std::cos(a), si = std::sin(a);
  const double ct = std::sqrt(1 - si * si / (n * n));
  const double rs = (ci - n * ct) / (ci + n * ct), rp = (n * ci - ct) / (n * ci + ct);
  return (rs * rs + rp * rp) / 2;
}

}  // namespace lampyris::testing
