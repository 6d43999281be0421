// A grid value that is not a luminous intensity (NaN, infinite, negative) is refused with an
// error naming the bin and the test point, never judged: before, a NaN at a point was merely
// undecided and a negative one passed every maximum (−1 cd ≤ 260 cd).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "grid_maker.h"
#include "lampyris/regulation/checker.h"

namespace lampyris::regulation {
namespace {

using testing::dataDir;

struct BadValue {
  const char* what;  // which array
  double value;
  const char* expected;  // in the message
};

TEST(RefusedValues, NanInfiniteOrNegativeAtATestPointIsAnErrorNamingIt) {
  const Regulation reg = loadRegulation({"UN-R148", "stop", "S1", "red"}, dataDir()).value();
  const IntensityGrid good = testing::passingGrid(reg, 0.69, 0.30);
  ASSERT_TRUE(check(reg, good).ok());
  const TestPoint& p = reg.points[3];
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  for (const BadValue& b : {BadValue{"Y", nan, "found intensity nan cd"}, BadValue{"Y", -1, "found intensity -1 cd"},
                            BadValue{"Y", inf, "found intensity inf cd"}, BadValue{"X", nan, "found X nan cd"},
                            BadValue{"Z", -0.5, "found Z -0.5 cd"}}) {
    IntensityGrid g = good;
    int ih, iv;
    ASSERT_TRUE(binCentredOn(g, p.at, ih, iv));
    std::vector<double>& values = b.what[0] == 'Y' ? g.Y : b.what[0] == 'X' ? g.X : g.Z;
    values[g.index(ih, iv)] = b.value;
    const auto v = check(reg, g);
    ASSERT_FALSE(v.ok()) << b.expected << ": judged " << toString(v->verdict);
    const std::string& m = v.error().message;
    EXPECT_NE(m.find(b.expected), std::string::npos) << m;
    EXPECT_NE(m.find("(test point " + p.name + ")"), std::string::npos) << m;
    EXPECT_FALSE(allDecided(reg, g, {}));  // as a stop rule: never "decided"
  }
}

// Off the test points too: the colour and the maximum-everywhere rule read every bin.
TEST(RefusedValues, ANegativeBinOffThePointsIsAnError) {
  const Regulation reg = loadRegulation({"UN-R148", "stop", "S1", "red"}, dataDir()).value();
  IntensityGrid g = testing::passingGrid(reg, 0.69, 0.30);
  g.Y[0] = -3;
  const auto v = check(reg, g);
  ASSERT_FALSE(v.ok());
  char expected[120];
  std::snprintf(expected, sizeof expected, "found intensity -3 cd in the bin at H = %g, V = %g deg,", g.h.at(0),
                g.v.at(0));
  EXPECT_NE(v.error().message.find(expected), std::string::npos) << v.error().message;
  EXPECT_EQ(v.error().message.find("test point"), std::string::npos) << v.error().message;
}

}  // namespace
}  // namespace lampyris::regulation
