// Acceptance 3: the regulation's (H, V) against directions worked out by hand, including the
// large angles of the fields (H = ±80°, V = ±15°), and the checker reading the bin of that
// direction. Hand values: sin 80° = 0.984807753, cos 80° = 0.173648178, sin 15° = 0.258819045,
// cos 15° = 0.965925826; cos 15°·sin 80° = 0.951251242, cos 15°·cos 80° = 0.167731259.
#include <gtest/gtest.h>

#include <cmath>

#include "grid_maker.h"
#include "lampyris/photometry/goniometer.h"
#include "lampyris/regulation/checker.h"

namespace lampyris::regulation {
namespace {

// A rear lamp on a vehicle with x forward... here: reference axis rearward (−y), up +z, and
// `right` = +x (to the right of an observer behind the lamp looking along the beam).
GoniometricFrame rearLamp() {
  return GoniometricFrame::make({0, -1, 0}, {0, 0, 1}, {1, 0, 0}, AngleConvention::VerticalPolar).value();
}

struct HandCase {
  double h, v;
  Vec3d world;
};

// World direction = right·r + up·u + axis·a with (r, u, a) = (cos V sin H, sin V, cos V cos H):
// x = r, z = u, y = −a.
const HandCase kCases[] = {
    {0, 0, {0, -1, 0}},
    {80, 0, {0.984807753, -0.173648178, 0}},
    {-80, 0, {-0.984807753, -0.173648178, 0}},
    {0, 15, {0, -0.965925826, 0.258819045}},
    {0, -15, {0, -0.965925826, -0.258819045}},
    {80, 15, {0.951251242, -0.167731259, 0.258819045}},
    {-80, 15, {-0.951251242, -0.167731259, 0.258819045}},
    {80, -15, {0.951251242, -0.167731259, -0.258819045}},
    {-80, -15, {-0.951251242, -0.167731259, -0.258819045}},
    {45, 0, {0.707106781, -0.707106781, 0}},
};

TEST(RegulationMapping, HandWorkedDirections) {
  const auto f = rearLamp();
  for (const auto& c : kCases) {
    const HV hv = f.toHV(c.world);
    EXPECT_NEAR(hv.hDeg, c.h, 1e-6) << c.h << ", " << c.v;
    EXPECT_NEAR(hv.vDeg, c.v, 1e-6) << c.h << ", " << c.v;
    const Vec3d d = f.toDirection({c.h, c.v});
    EXPECT_NEAR(d.x, c.world.x, 1e-9);
    EXPECT_NEAR(d.y, c.world.y, 1e-9);
    EXPECT_NEAR(d.z, c.world.z, 1e-9);
  }
  // Lines of constant V are cones about the vertical axis: at V = 15 the elevation of the ray
  // stays 15 deg whatever H (the z component is sin 15 for H = 0 and H = 80).
  EXPECT_NEAR(f.toDirection({80, 15}).z, f.toDirection({0, 15}).z, 1e-12);
  // The other convention reads the same ray differently: horizontal_polar H = asin(r) =
  // asin(0.951251242) = 72.03 deg, not 80. The convention matters at the field's edge.
  const auto hp = GoniometricFrame::make({0, -1, 0}, {0, 0, 1}, {1, 0, 0}, AngleConvention::HorizontalPolar).value();
  EXPECT_NEAR(hp.toHV({0.951251242, -0.167731259, 0.258819045}).hDeg, 72.03, 0.01);
}

// The checker reads the bin centred on a test direction: a grid filled with a function of the
// world direction gives, at the field corner (80, -15), that function of the hand direction.
TEST(RegulationMapping, CheckerReadsTheBinOfTheHandDirection) {
  auto reg = loadRegulation({"UN-R148", "direction_indicator", "2a", "amber"}, testing::dataDir());
  ASSERT_TRUE(reg.ok()) << reg.error().toString();
  const auto f = rearLamp();
  IntensityGrid g;
  g.h = {-85, 85, 5};
  g.v = {-20, 20, 5};
  g.resize();
  // I(d) = 100 + 50 x + 20 z in the world frame: distinct at every corner of the field.
  for (int iv = 0; iv < g.v.count(); ++iv)
    for (int ih = 0; ih < g.h.count(); ++ih) {
      const Vec3d d = f.toDirection({g.h.at(ih), g.v.at(iv)});
      const size_t i = g.index(ih, iv);
      g.Y[i] = 100 + 50 * d.x + 20 * d.z;
      g.X[i] = g.Y[i];
      g.Z[i] = 0.01 * g.Y[i];
    }
  auto v = check(*reg, g);
  ASSERT_TRUE(v.ok()) << v.error().toString();
  // The field rule's worst direction is the one of least intensity: (−80, −15) by hand,
  // 100 − 50·0.951251242 − 20·0.258819045 = 47.261058.
  const RuleResult& field = v->rules[0];
  EXPECT_EQ(field.worst.hDeg, -45);  // outboard +H: the field spans H −45 … 80, so −45 is the far inboard edge
  EXPECT_EQ(field.worst.vDeg, -15);
  EXPECT_NEAR(field.worstValueCd, 100 - 50 * 0.707106781 * 0.965925826 - 20 * 0.258819045, 1e-6);
  // With outboard = −H the field reaches H = −80: its worst direction is then (−80, −15).
  Request left = reg->request;
  left.outboardSign = -1;
  auto regLeft = loadRegulation(left, testing::dataDir());
  ASSERT_TRUE(regLeft.ok());
  auto vl = check(*regLeft, g);
  ASSERT_TRUE(vl.ok());
  EXPECT_EQ(vl->rules[0].worst.hDeg, -80);
  EXPECT_EQ(vl->rules[0].worst.vDeg, -15);
  EXPECT_NEAR(vl->rules[0].worstValueCd, 100 - 50 * 0.951251242 - 20 * 0.258819045, 1e-6);
}

}  // namespace
}  // namespace lampyris::regulation
