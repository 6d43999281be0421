// The statistics module against published table values (Abramowitz & Stegun tables 26.1, 26.7,
// 26.8; any t or chi-square table gives the same digits).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "lampyris/core/statistics.h"

namespace lampyris {
namespace {

TEST(Statistics, GammaQMatchesClosedFormsAndTables) {
  // Q(1, x) = e^{−x}; Q(1/2, x) = erfc(√x).
  EXPECT_NEAR(gammaQ(1, 2.5), std::exp(-2.5), 1e-13);
  EXPECT_NEAR(gammaQ(0.5, 3.0), std::erfc(std::sqrt(3.0)), 1e-13);
  EXPECT_NEAR(gammaQ(10, 4), 1 - 0.0081322428, 1e-9);  // P(10, 4)
  // Chi-square critical values at 5 %: 3.841459 (1 dof), 18.307038 (10 dof), 124.342113 (100 dof).
  EXPECT_NEAR(chiSquareTail(3.841459, 1), 0.05, 1e-7);
  EXPECT_NEAR(chiSquareTail(18.307038, 10), 0.05, 1e-7);
  EXPECT_NEAR(chiSquareTail(124.342113, 100), 0.05, 1e-7);
}

TEST(Statistics, StudentAndNormalQuantilesMatchTables) {
  // t(0.975) = 2.228139 at 10 dof, 2.570582 at 5 dof; z(0.975) = 1.959964, z(0.995) = 2.575829.
  EXPECT_NEAR(studentTwoSidedTail(2.228139, 10), 0.05, 1e-7);
  EXPECT_NEAR(studentTwoSidedTail(2.570582, 5), 0.05, 1e-7);
  EXPECT_NEAR(normalQuantile(0.975), 1.959964, 1e-6);
  EXPECT_NEAR(normalQuantile(0.995), 2.575829, 1e-6);
  EXPECT_NEAR(familyThreshold(1, 10, 0.05), 2.228139, 1e-6);
  EXPECT_NEAR(familyThreshold(1, std::numeric_limits<double>::infinity(), 0.05), 1.959964, 1e-6);
  // Bonferroni over 5 comparisons at 5 %: the two-sided 1 % point, 2.575829 for the normal.
  EXPECT_NEAR(familyThreshold(5, std::numeric_limits<double>::infinity(), 0.05), 2.575829, 1e-6);
}

TEST(Statistics, SidakAndVariance) {
  EXPECT_NEAR(sidakThreshold(0.01, 1), 0.01, 1e-15);
  EXPECT_NEAR(1 - std::pow(1 - sidakThreshold(0.01, 7), 7), 0.01, 1e-15);
  EXPECT_NEAR(sampleVariance({1, 2, 3, 4}), 5.0 / 3, 1e-15);
  EXPECT_TRUE(std::isnan(sampleVariance({1})));
}

}  // namespace
}  // namespace lampyris
