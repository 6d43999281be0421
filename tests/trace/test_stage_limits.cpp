// The progressive driver's limits (StageLimits, the one struct DriverOptions, ImageOptions and
// ProgressiveOptions share): validate() names the first limit out of range, and runProgressive
// validates its options itself: out of range, it traces nothing and says why in its status.
#include <gtest/gtest.h>

#include "lampyris/trace/path/progressive.h"

namespace lampyris {

namespace {

// Passes of one photon each whose noise halves every pass.
class CountingEstimate final : public ProgressiveEstimate {
 public:
  PassTally trace(long) override {
    ++traced;
    return {{1.0}, 1};
  }
  void add(const PassTally& p) override {
    ++passes_;
    photons_ += p.photons;
  }
  [[nodiscard]] long passes() const override { return passes_; }
  [[nodiscard]] long photons() const override { return photons_; }
  [[nodiscard]] double noise() const override { return passes_ == 0 ? INFINITY : 1.0 / double(1L << passes_); }
  long traced = 0;

 private:
  long passes_ = 0, photons_ = 0;
};

}  // namespace

TEST(StageLimits, ValidateNamesTheFirstLimitOutOfRange) {
  EXPECT_TRUE(StageLimits{}.validate());
  const StageLimits noPass{0, 10, 0.01, 1};
  ASSERT_FALSE(noPass.validate());
  EXPECT_EQ(noPass.validate().error().message, "found min_passes 0, expected ≥ 1");
  const StageLimits fewerMax{5, 4, 0.01, 1};
  ASSERT_FALSE(fewerMax.validate());
  EXPECT_EQ(fewerMax.validate().error().message, "found max_passes 4, expected ≥ min_passes");
  EXPECT_FALSE((StageLimits{1, 4, -1, 1}.validate()));
  EXPECT_FALSE((StageLimits{1, 4, NAN, 1}.validate()));
  EXPECT_FALSE((StageLimits{1, 4, 0.01, -1}.validate()));
  DriverOptions d;
  d.limits = fewerMax;
  EXPECT_EQ(d.validate().error().message, fewerMax.validate().error().message);
}

TEST(StageLimits, RunProgressiveRefusesOptionsOutOfRangeAndTracesNothing) {
  CountingEstimate e;
  DriverOptions d;
  d.limits = {3, 2, 0.0, 1e9};
  const DriverSummary s = runProgressive(e, d);
  ASSERT_FALSE(s.status);
  EXPECT_EQ(s.status.error().message, "found max_passes 2, expected ≥ min_passes");
  EXPECT_EQ(e.traced, 0);
  EXPECT_EQ(s.passes, 0);
}

TEST(StageLimits, RunProgressiveStopsAtTheLimitsItWasGiven) {
  CountingEstimate byPasses;
  DriverOptions d;
  d.limits = {2, 5, 0.0, 1e9};  // no noise target reachable: the pass limit stops it
  const DriverSummary s = runProgressive(byPasses, d);
  EXPECT_TRUE(s.status);
  EXPECT_EQ(s.passes, 5);
  EXPECT_EQ(s.reason, StopReason::PassLimit);

  CountingEstimate byNoise;
  d.limits = {2, 100, 0.1, 1e9};  // noise 1/2^p ≤ 0.1 from pass 4
  const DriverSummary n = runProgressive(byNoise, d);
  EXPECT_EQ(n.passes, 4);
  EXPECT_EQ(n.reason, StopReason::NoiseTarget);
}

}  // namespace lampyris
