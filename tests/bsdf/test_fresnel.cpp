#include <gtest/gtest.h>

#include "lampyris/bsdf/fresnel.h"

namespace lampyris {

// Normal incidence: R = ((n−1)/(n+1))²; grazing: R → 1; beyond the critical angle: TIR.
TEST(Fresnel, AnalyticLimits) {
  const double n = 1.49;
  EXPECT_NEAR(fresnelDielectric(1.0, n), ((n - 1) / (n + 1)) * ((n - 1) / (n + 1)), 1e-12);
  EXPECT_NEAR(fresnelDielectric(1e-9, n), 1.0, 1e-6);
  EXPECT_DOUBLE_EQ(fresnelDielectric(0.5, 1 / n), 1.0);                          // 60° inside PMMA > 42.2° critical
  EXPECT_NEAR(fresnelDielectric(1.0, 1 / n), fresnelDielectric(1.0, n), 1e-12);  // symmetric at normal
}

}  // namespace lampyris
