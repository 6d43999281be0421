#pragma once
// A unit vector in 4 bytes, for the millions of visibility points a camera pass stores: the
// octahedral map (Cigolle et al. 2014, "A Survey of Efficient Representations for Independent
// Unit Vectors", JCGT 3(2)) with 16-bit coordinates, the code chosen among its four nearest
// for the least angular error. Worst case 4.3e-5 rad over 10⁶ random directions
// (test_packed_values), well inside what a BSDF evaluation at a visibility point can resolve.
#include <cmath>
#include <cstdint>

#include "lampyris/core/vec.h"

namespace lampyris {

class PackedUnitVector {
 public:
  PackedUnitVector() = default;
  static PackedUnitVector pack(const Vec3d& unit);
  [[nodiscard]] Vec3d unpack() const { return decode(u_, v_); }

 private:
  static Vec3d decode(int16_t u, int16_t v);
  int16_t u_ = 0, v_ = 0;
};

}  // namespace lampyris
