// The packed forms a visibility point stores, against their stated precision: unit vectors to
// 5e-5 rad (octahedral 2 × 16 bits), throughputs to ±0.07 % relative (log2 in 1/512 steps),
// zero exact. Independent answers: the angle between original and unpacked vector, the ratio.
#include <gtest/gtest.h>

#include <cmath>

#include "lampyris/core/rng.h"
#include "lampyris/core/sampling.h"
#include "lampyris/trace/path/packed_spectrum.h"
#include "lampyris/trace/path/packed_unit_vector.h"

namespace lampyris {

TEST(PackedUnitVector, EveryDirectionComesBackWithin5e5Radians) {
  Rng rng(21, 0, 0);
  double worst = 0;
  auto check = [&](const Vec3d& n) {
    const Vec3d back = PackedUnitVector::pack(n).unpack();
    EXPECT_NEAR(length(back), 1.0, 1e-12);
    worst = std::max(worst, std::acos(std::clamp(dot(back, n), -1.0, 1.0)));
  };
  for (int i = 0; i < 1000000; ++i) check(sampleUniformSphere(rng.uniform(), rng.uniform()));
  // The axes, the octahedron's edges and the fold at z = 0, where the map is least regular.
  for (const Vec3d& n : {Vec3d{0, 0, 1}, Vec3d{0, 0, -1}, Vec3d{1, 0, 0}, Vec3d{-1, 0, 0}, Vec3d{0, 1, 0},
                         Vec3d{0, -1, 0}, normalize(Vec3d{1, 1, 0}), normalize(Vec3d{-1, 1, 1e-9}),
                         normalize(Vec3d{1, -1, -1e-9}), normalize(Vec3d{-1, -1, -1})})
    check(n);
  EXPECT_LT(worst, 5e-5) << "worst angular error " << worst << " rad";
}

TEST(PackedSpectrum, ValuesKeepTheirRelativePrecisionAndZeroIsExact) {
  Rng rng(22, 0, 0);
  const double bound = std::exp2(PackedSpectrum::kStep / 2) - 1;  // half a step of log2
  double worst = 0;
  for (int i = 0; i < 20000; ++i) {
    SpectralValues v;
    for (float& x : v) x = float(std::exp2(120 * rng.uniform() - 60));  // 1e-18 … 1e18
    v[size_t(i % kSpectralNodes)] = 0;
    const PackedSpectrum p = PackedSpectrum::pack(v);
    for (size_t k = 0; k < v.size(); ++k) {
      if (v[k] == 0) {
        ASSERT_EQ(p[k], 0.0);
        continue;
      }
      worst = std::max(worst, std::abs(p[k] / double(v[k]) - 1));
    }
  }
  EXPECT_LE(worst, bound * (1 + 1e-9));
  EXPECT_LT(bound, 7e-4);
}

}  // namespace lampyris
