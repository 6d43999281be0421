// The same seed gives a bit-identical intensity.csv with 1 and with 2
// threads; the same scene in millimetres and in metres gives the same candela within noise:
// every bin, the peak bin and the flux in the grid.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cli.h"
#include "cup_scene.h"
#include "grid_compare.h"
#include "lampyris/core/statistics.h"
#include "lampyris/photometry/intensity_grid.h"
#include "trace_harness.h"

namespace lampyris {

namespace {

using testing::cupScene;

}  // namespace

TEST(Determinism, SameSeedIsBitIdenticalWithOneAndTwoThreads) {
  const auto dir = testing::testDir("threads");
  const std::string scene = testing::writeText(dir / "scene.yaml", cupScene("mm", 1, 50000, 3));
  for (const char* n : {"1", "2"}) {
    const auto r = testing::runLampyris(
        "run " + scene + " --seed 7 --threads " + n + " --out " + (dir / (std::string("t") + n)).string(), dir);
    ASSERT_EQ(r.exitCode, 0) << r.err;
  }
  const std::string one = testing::slurp(dir / "t1" / "intensity.csv"),
                    two = testing::slurp(dir / "t2" / "intensity.csv");
  EXPECT_GT(one.size(), 1000u);
  EXPECT_EQ(one, two);
  // A different seed must change the numbers (the comparison above can fail).
  const auto r3 = testing::runLampyris("run " + scene + " --seed 8 --threads 2 --out " + (dir / "t3").string(), dir);
  ASSERT_EQ(r3.exitCode, 0) << r3.err;
  EXPECT_NE(one, testing::slurp(dir / "t3" / "intensity.csv"));
}

TEST(Units, MillimetresAndMetresGiveTheSameCandela) {
  const long passes = 8;
  auto mm = testing::traceScene(testing::testDir("units_mm"), cupScene("mm", 1, 100000, passes), 100000, passes, 3);
  auto m = testing::traceScene(testing::testDir("units_m"), cupScene("m", 1e-3, 100000, passes), 100000, passes, 4);
  const IntensityGrid &a = mm.grid, &b = m.grid;
  ASSERT_EQ(a.Y.size(), b.Y.size());
  // Welch-style: the difference of two independent estimates over its combined noise; dof of
  // the smaller sample (conservative).
  EXPECT_GT(testing::expectGridsAgreeWithinNoise(a, b, passes, "in mm", "in m"), 100);
  // A wrong unit scale that moves every bin within its own noise still moves the peak bin and
  // the flux in the grid (Σ I·Ω; σ the root-sum-square of the bins', an upper bound since a
  // photon lands in one bin only): each within its joint noise, t with P − 1 dof, family-wise
  // false alarm 1e-3 over the two. The peak is that of a + b: with equal noise, a − b is then
  // independent of the choice (the peak of a alone would pick a's largest upward fluctuation).
  size_t peak = 0;
  double fluxA = 0, fluxB = 0, varA = 0, varB = 0;
  for (int iv = 0; iv < a.v.count(); ++iv)
    for (int ih = 0; ih < a.h.count(); ++ih) {
      const size_t i = a.index(ih, iv);
      if (a.Y[i] + b.Y[i] > a.Y[peak] + b.Y[peak]) peak = i;
      const double omega = a.binSolidAngle(ih, iv);
      fluxA += a.Y[i] * omega;
      fluxB += b.Y[i] * omega;
      varA += std::pow(a.relNoise[i] * a.Y[i] * omega, 2);
      varB += std::pow(b.relNoise[i] * b.Y[i] * omega, 2);
    }
  const double t = familyThreshold(2, passes - 1);
  const double sigmaPeak = std::hypot(a.relNoise[peak] * a.Y[peak], b.relNoise[peak] * b.Y[peak]);
  std::printf("peak bin: %.3f cd in mm, %.3f cd in m (σ %.3f); flux in the grid %.4f, %.4f lm (σ %.4f); t %.2f\n",
              a.Y[peak], b.Y[peak], sigmaPeak, fluxA, fluxB, std::sqrt(varA + varB), t);
  EXPECT_LE(std::abs(a.Y[peak] - b.Y[peak]), t * sigmaPeak);
  EXPECT_LE(std::abs(fluxA - fluxB), t * std::sqrt(varA + varB));
}

}  // namespace lampyris
