// The far-field comparison of tests/support/grid_compare.h on simulated forward tallies (photon
// counts per bin and pass drawn from Poisson laws of known means): two tallies of the same lamp
// agree, and each kind of disagreement fails — a bin dark in one where the other holds dozens
// of photons, a lit bin 50 % off (2000 against 3000 photons: 14 sigma, where the t threshold of
// 8 passes over the 36 lit bins is 9.6) — while a bin lit by one stray photon does not.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "grid_compare.h"
#include "lampyris/core/rng.h"

namespace lampyris {
namespace {

constexpr long kPasses = 8;
constexpr double kLumensPerPhoton = 1e-4;

// Knuth's Poisson sampler (means here ≤ a few hundred per pass).
int poisson(double mean, Rng& rng) {
  const double limit = std::exp(-mean);
  int k = 0;
  for (double p = rng.uniform(); p > limit; p *= rng.uniform()) ++k;
  return k;
}

// A tally of P passes whose bin (ih, iv) receives Poisson(photons(ih, iv) / P) photons per pass,
// reduced as the far-field accumulator does: Y = mean flux / ΔΩ, rel = spread between passes.
IntensityGrid simulatedTally(const std::function<double(int, int)>& photons, uint64_t seed) {
  IntensityGrid g;
  g.h = {-45, 45, 10};
  g.v = {-45, 45, 10};
  g.resize();
  Rng rng(seed, 0, 0);
  for (int iv = 0; iv < g.v.count(); ++iv)
    for (int ih = 0; ih < g.h.count(); ++ih) {
      double sum = 0, sum2 = 0;
      for (long p = 0; p < kPasses; ++p) {
        const double flux = poisson(photons(ih, iv) / kPasses, rng) * kLumensPerPhoton * kPasses;
        sum += flux;
        sum2 += flux * flux;
      }
      const size_t i = g.index(ih, iv);
      const double mean = sum / kPasses, var = (sum2 - kPasses * mean * mean) / (kPasses - 1);
      g.Y[i] = g.X[i] = g.Z[i] = mean / g.binSolidAngle(ih, iv);
      g.relNoise[i] = mean > 0 ? std::sqrt(std::max(0.0, var) / kPasses) / mean : 0;
    }
  return g;
}

// A lamp lighting the upper-left of the grid with 400 photons per bin, the rest dark.
double lamp(int ih, int iv) { return ih + iv < 8 ? 400.0 : 0.0; }

TEST(GridCompare, TwoTalliesOfTheSameLampAgree) {
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    const auto r =
        testing::compareGrids(simulatedTally(lamp, seed), simulatedTally(lamp, seed + 100), kPasses, "a", "b");
    EXPECT_TRUE(r.failures.empty()) << r.failures.front();
    EXPECT_GT(r.compared, 30);
  }
}

TEST(GridCompare, ABinDarkInOneAndBrightInTheOtherFails) {
  // B lights a bin A never reaches with 30 photons: with equal photons A misses them all with
  // probability 2⁻³⁰.
  auto extra = [](int ih, int iv) { return ih == 9 && iv == 9 ? 30.0 : lamp(ih, iv); };
  const auto r = testing::compareGrids(simulatedTally(lamp, 1), simulatedTally(extra, 2), kPasses, "a", "b");
  ASSERT_EQ(r.failures.size(), 1u);
  EXPECT_NE(r.failures[0].find("H 45 V 45: dark in a"), std::string::npos) << r.failures[0];
  // The other way round too.
  const auto back = testing::compareGrids(simulatedTally(extra, 2), simulatedTally(lamp, 1), kPasses, "a", "b");
  ASSERT_EQ(back.failures.size(), 1u);
  EXPECT_NE(back.failures[0].find("dark in b"), std::string::npos) << back.failures[0];
}

TEST(GridCompare, ABinLitByAStrayPhotonIsDarkWithinNoise) {
  // B's extra bin expects 1.5 photons: A missing them is likely (2^{−1.5} = 0.35), not a failure.
  auto stray = [](int ih, int iv) { return ih == 9 && iv == 9 ? 1.5 : lamp(ih, iv); };
  int darkInOne = 0;
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    const auto r =
        testing::compareGrids(simulatedTally(lamp, seed), simulatedTally(stray, seed + 100), kPasses, "a", "b");
    EXPECT_TRUE(r.failures.empty()) << r.failures.front();
    darkInOne += r.darkInOne;
  }
  EXPECT_GT(darkInOne, 0);  // the case was exercised
}

TEST(GridCompare, ALitBinFiftyPercentOffFails) {
  auto brighter = [](int ih, int iv) { return ih == 1 && iv == 1 ? 3000.0 : lamp(ih, iv); };
  auto base = [](int ih, int iv) { return ih == 1 && iv == 1 ? 2000.0 : lamp(ih, iv); };
  const auto r = testing::compareGrids(simulatedTally(base, 1), simulatedTally(brighter, 2), kPasses, "a", "b");
  ASSERT_EQ(r.failures.size(), 1u);
  EXPECT_NE(r.failures[0].find("H -35 V -35"), std::string::npos) << r.failures[0];
}

}  // namespace
}  // namespace lampyris
