// The loaded limits against the published figures, typed in again from the regulation tables
// cited in data/regulations/SOURCES.md (an independent reading of the same tables): percentages
// and the Supplement 6 rounding, the FMVSS 60 % floor, maxima by band, variants (low mounting,
// D lamps, left-hand lamps).
#include <gtest/gtest.h>

#include <cmath>

#include "grid_maker.h"
#include "lampyris/regulation/checker.h"

namespace lampyris::regulation {
namespace {

using testing::dataDir;

struct Expect {
  const char* standard;
  const char* function;
  const char* category;
  const char* color;
  const char* point;  // FMVSS-style name
  double minCd, maxCd, nominalMinCd;
};

const TestPoint* find(const Regulation& r, const HV& at) {
  for (const auto& p : r.points)
    if (std::abs(p.at.hDeg - at.hDeg) < 1e-9 && std::abs(p.at.vDeg - at.vDeg) < 1e-9) return &p;
  return nullptr;
}

TEST(PublishedValues, PointLimits) {
  const double inf = INFINITY;
  const Expect table[] = {
      {"UN-R148", "rear_position", "R1", "red", "H-V", 4, 17, 4},
      {"UN-R148", "rear_position", "R1", "red", "H-10L", 1.4, 17, 1.4},              // 35 % of 4
      {"UN-R148", "rear_position", "R1", "red", "5U-20R", 0.4, 17, 0.4},             // 10 % of 4
      {"UN-R148", "rear_position", "R2", "red", "10D-5L", 0.8, 42, 0.8},             // 20 % of 4
      {"UN-R148", "front_position", "A", "white", "H-5R", 3.6, 140, 3.6},            // 90 % of 4
      {"UN-R148", "stop", "S1", "red", "H-5R", 54, 260, 54},                         // 90 % of 60
      {"UN-R148", "stop", "S2", "red", "5U-V", 42, 730, 42},                         // 70 % of 60
      {"UN-R148", "stop", "S3", "red", "10U-10L", 8, 110, 8},                        // 32 % of 25
      {"UN-R148", "stop", "S4", "red", "5D-10R", 16, 160, 16},                       // 64 % of 25
      {"UN-R148", "stop", "MS", "red", "H-10R", 14, 260, 14},                        // 35 % of 40
      {"UN-R148", "direction_indicator", "1", "amber", "H-10R", 61.2, 1200, 61.2},   // 35 % of 175 = 61.25 → 61.2
      {"UN-R148", "direction_indicator", "11", "amber", "H-10R", 31.5, 1200, 31.5},  // 35 % of 90
      {"UN-R148", "direction_indicator", "2a", "amber", "5U-20L", 5, 500, 5},
      {"UN-R148", "direction_indicator", "6", "amber", "H-5R", 50, 280, 50},     // 100 % at H5 V0
      {"UN-R148", "direction_indicator", "6", "amber", "30U-60R", 10, 280, 10},  // 20 % of 50
      {"UN-R148", "reversing", "", "white", "H-V", 80, 300, 80},
      {"UN-R148", "reversing", "", "white", "5D-45L", 15, 600, 15},
      {"UN-R148", "rear_fog", "F1", "red", "H-10L", 150, 300, 150},
      {"UN-R148", "rear_fog", "F2", "red", "2.5D-V", 150, 840, 150},
      {"UN-R148", "parking", "rear", "red", "5U-V", 1.4, 30, 1.4},
      {"SAE-J586", "stop", "1", "red", "H-V", 48, 300, 80},  // 60 % floor
      {"SAE-J586", "stop", "3", "red", "5U-20L", 9, 420, 15},
      {"FMVSS-108", "stop", "2", "red", "H-10R", 28.2, 360, 47},
      {"SAE-J585", "tail", "1", "red", "H-V", 2, 18, 2},        // group alternative: no floor
      {"SAE-J585", "tail", "1", "red", "5D-V", 1.8, inf, 1.8},  // 18 cd at H and above only
      {"SAE-J585", "tail", "3", "red", "5D-V", 4.5, 25, 4.5},
      {"SAE-J588", "turn", "front_1", "amber", "H-V", 120, inf, 200},
      {"SAE-J588", "turn", "rear_1", "amber", "H-5L", 78, 750, 130},
      {"SAE-J588", "turn", "rear_1_wide", "amber", "H-5L", 72, 750, 120},
      {"SAE-J588", "turn", "rear_2", "red", "10U-5R", 11.4, 360, 19},
      {"SAE-J586", "high_mounted_stop", "", "red", "10U-10L", 4.8, 160, 8},
      {"FMVSS-108", "backup", "single", "white", "H-V", 160, 600, 160},
      {"FMVSS-108", "backup", "each_of_two", "white", "5D-V", 80, inf, 80},
      {"FMVSS-108", "parking", "", "amber", "5D-V", 2.8, 250, 2.8},
      {"FMVSS-108", "parking", "", "white", "5U-V", 2.8, 125, 2.8},
  };
  for (const auto& e : table) {
    Request r{e.standard, e.function, e.category, e.color};
    auto reg = loadRegulation(r, dataDir());
    ASSERT_TRUE(reg.ok()) << reg.error().toString();
    auto at = parsePointName(e.point);
    ASSERT_TRUE(at.ok());
    const TestPoint* p = find(*reg, *at);
    ASSERT_NE(p, nullptr) << reg->title() << " has no point " << e.point;
    EXPECT_DOUBLE_EQ(p->minCd, e.minCd) << reg->title() << " " << e.point;
    EXPECT_DOUBLE_EQ(p->nominalMinCd, e.nominalMinCd) << reg->title() << " " << e.point;
    if (std::isfinite(e.maxCd)) {
      EXPECT_DOUBLE_EQ(p->maxCd, e.maxCd) << reg->title() << " " << e.point;
    } else
      EXPECT_FALSE(std::isfinite(p->maxCd)) << reg->title() << " " << e.point;
  }
}

TEST(PublishedValues, CountsGroupsAndFields) {
  auto r1 = loadRegulation({"UN-R148", "rear_position", "R1", ""}, dataDir());
  ASSERT_TRUE(r1.ok());
  EXPECT_EQ(r1->points.size(), 19u);    // Figure A3-I
  EXPECT_EQ(r1->request.color, "red");  // the category's colour by default
  EXPECT_DOUBLE_EQ(r1->field.minCd, 0.05);
  // Field 45 in, 80 out, 15 up, 15 down every 5 degrees: 26 × 7 directions.
  EXPECT_EQ(r1->field.points.size(), 26u * 7u);
  ASSERT_EQ(r1->maxEverywhere.size(), 1u);
  EXPECT_DOUBLE_EQ(r1->maxEverywhere[0].maxCd, 17);
  auto s3 = loadRegulation({"UN-R148", "stop", "S3", "red"}, dataDir());
  ASSERT_TRUE(s3.ok());
  EXPECT_EQ(s3->points.size(), 18u);            // Figure A3-III
  EXPECT_EQ(s3->field.points.size(), 5u * 4u);  // H -10..10, V -5..10 every 5
  auto stop = loadRegulation({"SAE-J586", "stop", "1", "red"}, dataDir());
  ASSERT_TRUE(stop.ok());
  EXPECT_EQ(stop->points.size(), 19u);
  ASSERT_EQ(stop->groups.size(), 5u);
  EXPECT_DOUBLE_EQ(stop->groups[2].minTotalCd, 380);
  EXPECT_EQ(stop->groups[2].points.size(), 5u);
  EXPECT_TRUE(stop->maxEverywhere.empty());
  auto chmsl = loadRegulation({"SAE-J586", "high_mounted_stop", "", ""}, dataDir());
  ASSERT_TRUE(chmsl.ok());
  EXPECT_EQ(chmsl->points.size(), 18u);
  EXPECT_DOUBLE_EQ(chmsl->groups[3].minTotalCd, 32);
  auto backup = loadRegulation({"FMVSS-108", "reversing", "single", ""}, dataDir());
  ASSERT_TRUE(backup.ok());
  EXPECT_EQ(backup->points.size(), 22u);
  EXPECT_EQ(backup->groups.size(), 6u);
  auto fog = loadRegulation({"UN-R148", "rear_fog", "F1", ""}, dataDir());
  ASSERT_TRUE(fog.ok());
  EXPECT_EQ(fog->points.size(), 41u + 21u - 1u);  // H line every 0.5 (41), V line (21), H-V once
  auto side5 = loadRegulation({"UN-R148", "direction_indicator", "5", ""}, dataDir());
  ASSERT_TRUE(side5.ok());
  EXPECT_TRUE(side5->points.empty());
  EXPECT_EQ(side5->field.points.size(), 12u * 7u);  // H 5..60 outward, V -15..15, every 5
  EXPECT_DOUBLE_EQ(side5->field.minCd, 0.6);
}

TEST(Variants, LowMountingDropsOrMovesPointsBelow5D) {
  Request r{"UN-R148", "stop", "S1", "red"};
  r.mounting = Mounting::Low;
  auto low = loadRegulation(r, dataDir());
  ASSERT_TRUE(low.ok()) << low.error().toString();
  EXPECT_EQ(low->points.size(), 17u);  // the two 10D points go (Annex 3 section 1.1)
  for (const auto& p : low->points) EXPECT_GE(p.at.vDeg, -5);
  // Field: 5 down; below H only 20 inboard.
  for (const auto& d : low->field.points) {
    EXPECT_GE(d.vDeg, -5);
    if (d.vDeg < 0) {
      EXPECT_GE(d.hDeg, -20);
    }
  }
  Request us{"SAE-J586", "stop", "1", "red"};
  us.mounting = Mounting::Low;
  auto usLow = loadRegulation(us, dataDir());
  ASSERT_TRUE(usLow.ok());
  ASSERT_EQ(usLow->points.size(), 19u);  // FMVSS: met at 5 D instead
  const TestPoint* moved = nullptr;
  for (const auto& p : usLow->points)
    if (p.name == "10D-5L") moved = &p;
  ASSERT_NE(moved, nullptr);
  EXPECT_EQ(moved->at.vDeg, -5);
  EXPECT_EQ(moved->at.hDeg, -5);
  Request s3{"UN-R148", "stop", "S3", "red"};
  s3.mounting = Mounting::Low;
  EXPECT_FALSE(loadRegulation(s3, dataDir()).ok());  // S3 has no low-mounted variant
}

TEST(Variants, MarkedDAndHighMountAndLeftLamp) {
  Request d{"UN-R148", "rear_position", "R1", "red"};
  d.markedD = true;
  auto rd = loadRegulation(d, dataDir());
  ASSERT_TRUE(rd.ok());
  for (const auto& p : rd->points) EXPECT_DOUBLE_EQ(p.maxCd, 8.5);
  Request h{"UN-R148", "rear_position", "R1", "red"};
  h.mounting = Mounting::High;
  auto rh = loadRegulation(h, dataDir());
  ASSERT_TRUE(rh.ok());
  double up = -90;
  for (const auto& p : rh->field.points) up = std::max(up, p.vDeg);
  EXPECT_EQ(up, 5);
  Request left{"UN-R148", "rear_position", "R1", "red"};
  left.outboardSign = -1;
  auto rl = loadRegulation(left, dataDir());
  ASSERT_TRUE(rl.ok());
  double minH = 0, maxH = 0;
  for (const auto& p : rl->field.points) {
    minH = std::min(minH, p.hDeg);
    maxH = std::max(maxH, p.hDeg);
  }
  EXPECT_EQ(minH, -80);  // outboard is −H for this lamp
  EXPECT_EQ(maxH, 45);
}

TEST(PointNames, ParseAndPrint) {
  struct {
    const char* name;
    double h, v;
  } cases[] = {{"H-V", 0, 0},     {"5U-20L", -20, 5}, {"10D-5R", 5, -10},
               {"H-45L", -45, 0}, {"5U-V", 0, 5},     {"2.5D-V", 0, -2.5}};
  for (const auto& c : cases) {
    auto hv = parsePointName(c.name);
    ASSERT_TRUE(hv.ok()) << c.name;
    EXPECT_EQ(hv->hDeg, c.h);
    EXPECT_EQ(hv->vDeg, c.v);
    EXPECT_EQ(pointName(*hv), c.name);
  }
  for (const char* bad : {"", "HV", "5X-20L", "5U-20", "U-20L", "-5U-20L"})
    EXPECT_FALSE(parsePointName(bad).ok()) << bad;
}

}  // namespace
}  // namespace lampyris::regulation
