#pragma once
// Affine transform in double: 3x3 linear part and a translation. Named aFromB by the frames it
// maps between (worldFromPart). Normals transform by the inverse transpose.
#include <array>
#include <string>

#include "lampyris/core/vec.h"

namespace lampyris {

class Transform {
 public:
  Transform() = default;  // identity
  static Transform translate(const Vec3d& t);
  static Transform scale(double s);
  // Rotations about x, then y, then z (extrinsic), angles in degrees.
  static Transform rotateXYZDeg(const Vec3d& anglesDeg);

  [[nodiscard]] Vec3d point(const Vec3d& p) const;
  [[nodiscard]] Vec3d vector(const Vec3d& v) const;
  [[nodiscard]] Vec3d normal(const Vec3d& n) const;             // not normalised
  [[nodiscard]] Transform operator*(const Transform& o) const;  // (this * o)(p) = this(o(p))
  [[nodiscard]] Transform inverse() const;
  [[nodiscard]] double determinant() const;
  [[nodiscard]] bool isIdentity() const;
  [[nodiscard]] std::string toString() const;

 private:
  std::array<std::array<double, 3>, 3> m_{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  Vec3d t_{};
};

}  // namespace lampyris
