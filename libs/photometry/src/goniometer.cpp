#include "lampyris/photometry/goniometer.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace lampyris {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

std::string toString(AngleConvention c) {
  return c == AngleConvention::VerticalPolar ? "vertical_polar" : "horizontal_polar";
}

Result<GoniometricFrame> GoniometricFrame::make(const Vec3d& axis, const Vec3d& up, const Vec3d& right,
                                                AngleConvention convention) {
  if (!(length(axis) > 0) || !isFinite(axis)) return Error{"", 0, 0, "intensity axis is zero or not finite"};
  GoniometricFrame f;
  f.convention_ = convention;
  f.axis_ = normalize(axis);
  Vec3d u = up - f.axis_ * dot(up, f.axis_);
  if (!(length(u) > 1e-9 * length(up)))
    return Error{"", 0, 0, "found `up` parallel to `axis`, expected a direction across it"};
  f.up_ = normalize(u);
  const Vec3d rightHanded = cross(f.up_, f.axis_);
  if (length(right) == 0) {
    f.right_ = rightHanded;
  } else {
    const double s = dot(right, rightHanded);
    if (std::abs(s) < 0.5 * length(right))
      return Error{"", 0, 0,
                   "found `right` not across both `axis` and `up`, expected a direction perpendicular to them"};
    f.right_ = s > 0 ? rightHanded : -rightHanded;
  }
  return f;
}

HV GoniometricFrame::toHV(const Vec3d& d) const {
  const double r = dot(d, right_), u = dot(d, up_), a = dot(d, axis_);
  if (convention_ == AngleConvention::VerticalPolar)
    return {std::atan2(r, a) / kDeg, std::asin(std::clamp(u, -1.0, 1.0)) / kDeg};
  return {std::asin(std::clamp(r, -1.0, 1.0)) / kDeg, std::atan2(u, a) / kDeg};
}

Vec3d GoniometricFrame::toDirection(const HV& hv) const {
  const double h = hv.hDeg * kDeg, v = hv.vDeg * kDeg;
  double r, u, a;
  if (convention_ == AngleConvention::VerticalPolar) {
    r = std::cos(v) * std::sin(h);
    u = std::sin(v);
    a = std::cos(v) * std::cos(h);
  } else {
    r = std::sin(h);
    u = std::cos(h) * std::sin(v);
    a = std::cos(h) * std::cos(v);
  }
  return right_ * r + up_ * u + axis_ * a;
}

double cellSolidAngle(AngleConvention c, double h0, double h1, double v0, double v1) {
  if (c == AngleConvention::VerticalPolar) return (h1 - h0) * kDeg * (std::sin(v1 * kDeg) - std::sin(v0 * kDeg));
  return (v1 - v0) * kDeg * (std::sin(h1 * kDeg) - std::sin(h0 * kDeg));
}

}  // namespace lampyris
