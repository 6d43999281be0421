#pragma once
// Goniometric frames: the regulations' (H, V) angles of a direction. The lamp frame has
// `axis` (H = 0, V = 0), `up` (V grows toward it) and `right` (H grows toward it).
// For d with components (r, u, a) along right, up, axis (the intensity detector's keys, docs/scene-file.md):
//   vertical_polar:   V = asin(u), H = atan2(r, a)   (headlamp regulations' sphere; LM-63 type A)
//   horizontal_polar: H = asin(r), V = atan2(u, a)
// Angles in degrees.
#include <string>

#include "lampyris/core/error.h"
#include "lampyris/core/vec.h"

namespace lampyris {

enum class AngleConvention { VerticalPolar, HorizontalPolar };
std::string toString(AngleConvention c);  // "vertical_polar" / "horizontal_polar"

struct HV {
  double hDeg = 0, vDeg = 0;
};

class GoniometricFrame {
 public:
  GoniometricFrame() = default;
  // axis and up need not be unit or orthogonal: up is made orthogonal to axis; right = up × axis
  // unless given (then it must agree in sign with that product: a left-handed H is allowed).
  static Result<GoniometricFrame> make(const Vec3d& axis, const Vec3d& up, const Vec3d& right,
                                       AngleConvention convention);
  [[nodiscard]] HV toHV(const Vec3d& dirWorld) const;
  [[nodiscard]] Vec3d toDirection(const HV& hv) const;
  [[nodiscard]] AngleConvention convention() const { return convention_; }
  [[nodiscard]] const Vec3d& axis() const { return axis_; }
  [[nodiscard]] const Vec3d& up() const { return up_; }
  [[nodiscard]] const Vec3d& right() const { return right_; }

 private:
  Vec3d axis_{0, 0, 1}, up_{0, 1, 0}, right_{1, 0, 0};
  AngleConvention convention_ = AngleConvention::VerticalPolar;
};

// Solid angle (sr) of the cell [h0, h1] × [v0, v1] (degrees) in a convention: for vertical_polar
// ΔH·(sin V1 − sin V0), for horizontal_polar ΔV·(sin H1 − sin H0), angles in radians.
double cellSolidAngle(AngleConvention c, double h0Deg, double h1Deg, double v0Deg, double v1Deg);

}  // namespace lampyris
