#include "lampyris/photometry/photometric_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace lampyris {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Where `a` falls on a sorted axis: cell i and fraction t in [0, 1]; false outside.
bool locate(const std::vector<double>& axis, double a, size_t& i, double& t) {
  if (axis.size() == 1) {
    i = 0;
    t = 0;
    return a == axis[0];
  }
  if (!(a >= axis.front() && a <= axis.back())) return false;
  const auto up = std::upper_bound(axis.begin(), axis.end(), a);
  i = std::min(size_t(up - axis.begin()), axis.size() - 1) - 1;
  t = (a - axis[i]) / (axis[i + 1] - axis[i]);
  return true;
}

// Integrals over one interval [w0, w1] (radians) of the two linear hat functions times a weight
// (sin for type C's γ, cos for the elevation-like angle of types A and B), in closed form:
// W1 = ∫ (w − w0)/Δ g(w) dw, W0 = ∫ g(w) dw − W1.
struct HatWeights {
  double w0, w1;
};

HatWeights sinWeights(double a, double b) {
  const double d = b - a;
  const double total = std::cos(a) - std::cos(b);
  // ∫ (w − a) sin w dw = [sin w − w cos w + a cos w]
  const double w1 =
      ((std::sin(b) - b * std::cos(b) + a * std::cos(b)) - (std::sin(a) - a * std::cos(a) + a * std::cos(a))) / d;
  return {total - w1, w1};
}

HatWeights cosWeights(double a, double b) {
  const double d = b - a;
  const double total = std::sin(b) - std::sin(a);
  // ∫ (w − a) cos w dw = [cos w + w sin w − a sin w]
  const double w1 =
      ((std::cos(b) + b * std::sin(b) - a * std::sin(b)) - (std::cos(a) + a * std::sin(a) - a * std::sin(a))) / d;
  return {total - w1, w1};
}

double wrapDegrees360(double a) {
  double r = std::fmod(a, 360.0);
  if (r < 0) r += 360.0;
  return r;
}

}  // namespace

std::string toString(PhotometricType t) {
  switch (t) {
    case PhotometricType::A:
      return "A";
    case PhotometricType::B:
      return "B";
    case PhotometricType::C:
      return "C";
  }
  return "?";
}

std::string toString(HorizontalSymmetry s) {
  switch (s) {
    case HorizontalSymmetry::None:
      return "none";
    case HorizontalSymmetry::Rotational:
      return "rotational";
    case HorizontalSymmetry::Quadrant:
      return "quadrant (C0-C180 and C90-C270 planes)";
    case HorizontalSymmetry::PlaneC0C180:
      return "about the C0-C180 plane";
    case HorizontalSymmetry::PlaneC90C270:
      return "about the C90-C270 plane";
    case HorizontalSymmetry::LeftRight:
      return "left-right (H = 0 plane)";
  }
  return "?";
}

HorizontalSymmetry PhotometricTable::symmetry() const {
  if (horizontalDeg.empty()) return HorizontalSymmetry::None;
  const double first = horizontalDeg.front(), last = horizontalDeg.back();
  if (type != PhotometricType::C)
    return first == 0 && horizontalDeg.size() > 1 ? HorizontalSymmetry::LeftRight : HorizontalSymmetry::None;
  if (horizontalDeg.size() == 1) return HorizontalSymmetry::Rotational;
  if (first == 90 && last == 270) return HorizontalSymmetry::PlaneC90C270;
  if (last <= 90) return HorizontalSymmetry::Quadrant;
  if (last <= 180) return HorizontalSymmetry::PlaneC0C180;
  return HorizontalSymmetry::None;
}

double PhotometricTable::intensityAt(double h, double v) const {
  if (verticalDeg.empty() || horizontalDeg.empty()) return 0;
  const HorizontalSymmetry sym = symmetry();
  size_t iv = 0;
  double tv = 0;
  if (!locate(verticalDeg, v, iv, tv)) return 0;
  const size_t nv = verticalDeg.size();
  auto along = [&](size_t ih) {
    const double a = candela[index(ih, iv)];
    return nv == 1 ? a : a + tv * (candela[index(ih, std::min(iv + 1, nv - 1))] - a);
  };
  if (sym == HorizontalSymmetry::Rotational) return along(0);
  if (type == PhotometricType::C) {
    h = wrapDegrees360(h);
    if (sym == HorizontalSymmetry::Quadrant) {
      if (h > 180) h = 360 - h;
      if (h > 90) h = 180 - h;
    } else if (sym == HorizontalSymmetry::PlaneC0C180) {
      if (h > 180) h = 360 - h;
    } else if (sym == HorizontalSymmetry::PlaneC90C270) {
      if (h < 90)
        h = 180 - h;
      else if (h > 270)
        h = 540 - h;
    } else if (h > horizontalDeg.back()) {
      // No symmetry: the gap between the last plane and 360° closes onto the first plane.
      const double span = horizontalDeg.front() + 360 - horizontalDeg.back();
      const double t = (h - horizontalDeg.back()) / span;
      const double a = along(horizontalDeg.size() - 1), b = along(0);
      return a + t * (b - a);
    }
  } else if (sym == HorizontalSymmetry::LeftRight) {
    h = std::abs(h);
  }
  size_t ih = 0;
  double th = 0;
  if (!locate(horizontalDeg, h, ih, th)) return 0;
  const double a = along(ih);
  if (th == 0) return a;
  return a + th * (along(ih + 1) - a);
}

double PhotometricTable::intensity(const Vec3d& d) const {
  const double x = d.x, y = d.y, z = d.z;
  switch (type) {
    case PhotometricType::C:
      return intensityAt(std::atan2(y, x) / kDeg, std::acos(std::clamp(z, -1.0, 1.0)) / kDeg);
    case PhotometricType::A:
      return intensityAt(std::atan2(x, z) / kDeg, std::asin(std::clamp(y, -1.0, 1.0)) / kDeg);
    case PhotometricType::B:
      return intensityAt(std::asin(std::clamp(x, -1.0, 1.0)) / kDeg, std::atan2(y, z) / kDeg);
  }
  return 0;
}

double PhotometricTable::integratedLumens() const {
  const size_t nv = verticalDeg.size(), nh = horizontalDeg.size();
  if (nv < 2 || nh == 0 || candela.size() != nv * nh) return 0;
  const HorizontalSymmetry sym = symmetry();
  // Weight on the vertical angle (types A and C) or on the horizontal one (type B).
  const bool weightOnVertical = type != PhotometricType::B;
  auto weights = [&](double a, double b) {
    return type == PhotometricType::C ? sinWeights(a * kDeg, b * kDeg) : cosWeights(a * kDeg, b * kDeg);
  };
  // Integral over one horizontal cell between planes p and q spanning dh degrees.
  auto horizontalCell = [&](size_t p, size_t q, double h0, double h1) {
    double sum = 0;
    for (size_t iv = 0; iv + 1 < nv; ++iv) {
      const double i00 = candela[index(p, iv)], i01 = candela[index(p, iv + 1)];
      const double i10 = candela[index(q, iv)], i11 = candela[index(q, iv + 1)];
      if (weightOnVertical) {
        const HatWeights w = weights(verticalDeg[iv], verticalDeg[iv + 1]);
        sum += 0.5 * (h1 - h0) * kDeg * ((i00 + i10) * w.w0 + (i01 + i11) * w.w1);
      } else {
        const HatWeights w = weights(h0, h1);
        sum += 0.5 * (verticalDeg[iv + 1] - verticalDeg[iv]) * kDeg * ((i00 + i01) * w.w0 + (i10 + i11) * w.w1);
      }
    }
    return sum;
  };
  if (sym == HorizontalSymmetry::Rotational) return horizontalCell(0, 0, 0, 360);
  double sum = 0;
  for (size_t ih = 0; ih + 1 < nh; ++ih) sum += horizontalCell(ih, ih + 1, horizontalDeg[ih], horizontalDeg[ih + 1]);
  if (type == PhotometricType::C && sym == HorizontalSymmetry::None &&
      horizontalDeg.back() < horizontalDeg.front() + 360)
    sum += horizontalCell(nh - 1, 0, horizontalDeg.back(), horizontalDeg.front() + 360);
  switch (sym) {
    case HorizontalSymmetry::Quadrant:
      return 4 * sum;
    case HorizontalSymmetry::PlaneC0C180:
    case HorizontalSymmetry::PlaneC90C270:
    case HorizontalSymmetry::LeftRight:
      return 2 * sum;
    default:
      return sum;
  }
}

double PhotometricTable::expectedLumens() const {
  if (statedLumens < 0) return -1;
  return statedLumens * (lightOutputRatio >= 0 ? lightOutputRatio : 1.0);
}

std::string PhotometricTable::toString() const {
  char buf[512];
  const double maxCd = candela.empty() ? 0 : *std::max_element(candela.begin(), candela.end());
  auto range = [](const std::vector<double>& a) {
    if (a.empty()) return std::string("none");
    char b[96];
    std::snprintf(b, sizeof b, "%zu from %g to %g deg", a.size(), a.front(), a.back());
    return std::string(b);
  };
  std::snprintf(buf, sizeof buf,
                "PhotometricTable{%s, type %s, vertical %s, horizontal %s, symmetry %s, stated %g lm, "
                "integral %.6g lm, max %.6g cd, %zu warnings}",
                format.c_str(), lampyris::toString(type).c_str(), range(verticalDeg).c_str(),
                range(horizontalDeg).c_str(), lampyris::toString(symmetry()).c_str(), statedLumens, integratedLumens(),
                maxCd, warnings.size());
  return buf;
}

std::string checkTableShape(const PhotometricTable& t) {
  const size_t nv = t.verticalDeg.size(), nh = t.horizontalDeg.size();
  char buf[256];
  if (nv < 2) return "found " + std::to_string(nv) + " vertical angles, expected at least 2";
  if (nh < 1) return "found no horizontal angle, expected at least 1";
  if (t.candela.size() != nv * nh)
    return "found " + std::to_string(t.candela.size()) + " candela values, expected " + std::to_string(nv * nh);
  for (const auto* axis : {&t.verticalDeg, &t.horizontalDeg})
    for (size_t i = 0; i < axis->size(); ++i) {
      if (!std::isfinite((*axis)[i])) return "found a non-finite angle";
      if (i > 0 && !((*axis)[i] > (*axis)[i - 1])) {
        std::snprintf(buf, sizeof buf, "found %s angle %g after %g, expected strictly increasing angles",
                      axis == &t.verticalDeg ? "vertical" : "horizontal", (*axis)[i], (*axis)[i - 1]);
        return buf;
      }
    }
  const double v0 = t.verticalDeg.front(), v1 = t.verticalDeg.back();
  const double h0 = t.horizontalDeg.front(), h1 = t.horizontalDeg.back();
  auto outside = [&](const char* which, double a, double b, double lo, double hi) -> std::string {
    if (a >= lo && b <= hi) return "";
    std::snprintf(buf, sizeof buf, "found %s angles from %g to %g deg, expected them within [%g, %g] for type %s",
                  which, a, b, lo, hi, toString(t.type).c_str());
    return buf;
  };
  std::string e;
  if (t.type == PhotometricType::C) {
    if (!(e = outside("vertical", v0, v1, 0, 180)).empty()) return e;
    if (nh > 1) {
      const bool ok = (h0 == 0 && (h1 == 90 || h1 == 180 || (h1 > 180 && h1 <= 360))) || (h0 == 90 && h1 == 270);
      if (!ok) {
        std::snprintf(buf, sizeof buf,
                      "found horizontal angles from %g to %g deg, expected 0 to 90, 180 or up to 360, or 90 to 270 "
                      "(the type C symmetries of LM-63)",
                      h0, h1);
        return buf;
      }
    }
  } else {
    if (nh < 2) return "found 1 horizontal angle, expected at least 2 for type " + toString(t.type);
    if (t.type == PhotometricType::A) {
      if (!(e = outside("vertical", v0, v1, -90, 90)).empty()) return e;
      if (!(e = outside("horizontal", h0, h1, -180, 180)).empty()) return e;
    } else {
      if (!(e = outside("vertical", v0, v1, -180, 180)).empty()) return e;
      if (!(e = outside("horizontal", h0, h1, -90, 90)).empty()) return e;
    }
  }
  // 1e12 cd is a thousand times the brightest searchlight: anything above is a corrupt file, and
  // its integral would overflow.
  for (double c : t.candela)
    if (!(std::isfinite(c) && c >= 0 && c <= 1e12)) {
      std::snprintf(buf, sizeof buf, "found candela value %g, expected a finite value in [0, 1e12] cd", c);
      return buf;
    }
  return "";
}

}  // namespace lampyris
