// The main job checked against values, not only "exit 0, pass": `lampyris evaluate` on the
// sample lamp's far field (tests/support/sample_lamp.h) gives the intensity at every UN R148
// test point and the colour of the stored long-run reference
// (tests/data/reference/rear-lamp.json; regenerate with tests/reference/make_rear_lamp_reference.sh)
// within noise. The test and the reference use different seeds (independent photons); each
// z = (test − reference)/√(σ_test² + σ_ref²), with σ from each run's own pass spread, must lie
// within the family-wise threshold (1e-3 over the points, their sum and the two chromaticity
// coordinates, t with the test's P − 1 dof: its noise dominates). The sum over the points
// (σ the root-sum-square: a photon lands in one bin only) catches a change of a few per cent
// that moves every point within its own noise. Physics within noise, never bit identity: the
// tracer's random sequences may change.
#include <gtest/gtest.h>

#include <cmath>

#include "lampyris/core/statistics.h"
#include "sample_lamp.h"

namespace lampyris {
namespace {

constexpr long kPhotonsPerPass = 200000, kPasses = 30, kSeed = 7;  // 6e6 photons: about 13 s on 2 cores

TEST(SampleLampValues, TestPointsAndColourMatchTheLongRunReference) {
  const testing::LampValues ref = testing::readReference(testing::kSampleLampReference);
  ASSERT_NE(ref.seed, kSeed) << "the reference must use other photons than the test";
  const auto dir = testing::testDir("sample_lamp_values");
  const std::string scene =
      testing::writeText(dir / "lamp.yaml", testing::sampleLampFarFieldScene(kPhotonsPerPass, kPasses));
  const auto r = testing::runLampyris(
      "evaluate " + scene + " --seed " + std::to_string(kSeed) + " --out " + (dir / "out").string(), dir);
  ASSERT_TRUE(r.exitCode == 0 || r.exitCode == 1) << r.err;  // the values are judged here, the verdict elsewhere
  const testing::LampValues got = testing::valuesOfRun(dir / "out");
  ASSERT_EQ(got.passes, kPasses);
  ASSERT_EQ(got.points.size(), ref.points.size());
  const double t = familyThreshold(double(ref.points.size() + 3), double(kPasses - 1));
  double sumGot = 0, sumRef = 0, varGot = 0, varRef = 0;
  for (size_t i = 0; i < ref.points.size(); ++i) {
    const testing::PointValue &a = got.points[i], &b = ref.points[i];
    ASSERT_EQ(a.name, b.name);
    ASSERT_EQ(a.hDeg, b.hDeg);
    ASSERT_EQ(a.vDeg, b.vDeg);
    const double sigma = std::hypot(a.relNoise * a.cd, b.relNoise * b.cd), z = (a.cd - b.cd) / sigma;
    EXPECT_LE(std::abs(z), t) << a.name << ": " << a.cd << " cd ± " << 100 * a.relNoise << " %, reference " << b.cd
                              << " cd ± " << 100 * b.relNoise << " % (z = " << z << ")";
    EXPECT_LT(b.relNoise, a.relNoise / 3) << a.name << ": the reference is too short to stand for the exact value";
    sumGot += a.cd;
    sumRef += b.cd;
    varGot += std::pow(a.relNoise * a.cd, 2);
    varRef += std::pow(b.relNoise * b.cd, 2);
  }
  const double zSum = (sumGot - sumRef) / std::sqrt(varGot + varRef);
  EXPECT_LE(std::abs(zSum), t) << "sum over the points " << sumGot << " cd ± " << std::sqrt(varGot) << ", reference "
                               << sumRef << " cd ± " << std::sqrt(varRef) << " (z = " << zSum << ")";
  const double sigma = std::hypot(got.colorSigma, ref.colorSigma);
  EXPECT_LE(std::abs(got.x - ref.x), t * sigma) << "x " << got.x << ", reference " << ref.x << ", sigma " << sigma;
  EXPECT_LE(std::abs(got.y - ref.y), t * sigma) << "y " << got.y << ", reference " << ref.y << ", sigma " << sigma;
  EXPECT_LT(ref.colorSigma, got.colorSigma / 3);
}

}  // namespace
}  // namespace lampyris
