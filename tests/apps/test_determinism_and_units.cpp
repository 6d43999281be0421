// The same seed gives a bit-identical intensity.csv with 1 and with 2
// threads; the same scene in millimetres and in metres gives the same candela within noise.
#include <gtest/gtest.h>

#include <cmath>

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
  double peakA = 0, peakB = 0;
  for (size_t i = 0; i < a.Y.size(); ++i) {
    peakA = std::max(peakA, a.Y[i]);
    peakB = std::max(peakB, b.Y[i]);
  }
  EXPECT_NEAR(peakA / peakB, 1.0, 0.05);
}

}  // namespace lampyris
