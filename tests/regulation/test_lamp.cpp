// A lamp of several functions: the night condition of variable categories (UN R148 section
// 4.8.3.4.2), "D" lamps checked with one lamp failed (section 4.8.3.2), the not-checked entries
// the lamp's checks cover, and the lamp's verdict.
#include <gtest/gtest.h>

#include <algorithm>

#include "grid_maker.h"
#include "lampyris/regulation/lamp.h"

namespace lampyris::regulation {
namespace {

using testing::dataDir;

Result<Regulation> loadWith(const std::string& standard, const std::string& function, const std::string& category,
                            const std::string& condition, bool markedD = false) {
  Request r{standard, function, category, ""};
  r.condition = condition;
  r.markedD = markedD;
  return loadRegulation(r, dataDir());
}

Regulation load(const std::string& standard, const std::string& function, const std::string& category,
                const std::string& condition = "", bool markedD = false) {
  auto r = loadWith(standard, function, category, condition, markedD);
  EXPECT_TRUE(r.ok()) << r.error().toString();
  return r.ok() ? *r : Regulation{};
}

Verdicts checked(const Regulation& reg, const IntensityGrid& g) {
  auto v = check(reg, g);
  EXPECT_TRUE(v.ok()) << v.error().toString();
  return v.ok() ? *v : Verdicts{};
}

// The values of the reference's table (SOURCES.md sections 2.1-2.5): the maximum at night,
// the field minimum at night (0: no field).
struct NightCase {
  const char *function, *category;
  bool markedD;
  double nightMaxCd, dayMaxCd, nightFieldMinCd;
};

class Night : public ::testing::TestWithParam<NightCase> {};

TEST_P(Night, SteadyMaximaOwnMinima) {
  const NightCase& c = GetParam();
  const Regulation day = load("UN-R148", c.function, c.category, "", c.markedD);
  const Regulation dayToo = load("UN-R148", c.function, c.category, "day", c.markedD);
  const Regulation night = load("UN-R148", c.function, c.category, "night", c.markedD);
  ASSERT_EQ(night.points.size(), day.points.size());
  for (size_t i = 0; i < day.points.size(); ++i) {
    EXPECT_EQ(night.points[i].minCd, day.points[i].minCd) << day.points[i].name;
    EXPECT_EQ(night.points[i].maxCd, c.nightMaxCd) << day.points[i].name;
    EXPECT_EQ(day.points[i].maxCd, c.dayMaxCd);
    EXPECT_EQ(dayToo.points[i].maxCd, c.dayMaxCd);
  }
  ASSERT_EQ(night.maxEverywhere.size(), 1u);
  EXPECT_EQ(night.maxEverywhere[0].maxCd, c.nightMaxCd);
  EXPECT_EQ(night.hasField, c.nightFieldMinCd > 0);
  if (night.hasField) {
    EXPECT_EQ(night.field.minCd, c.nightFieldMinCd);
    EXPECT_EQ(night.field.points.size(), day.field.points.size());
    EXPECT_NE(night.field.description.find(std::to_string(c.nightFieldMinCd).substr(0, 4)), std::string::npos)
        << night.field.description;
  }
  EXPECT_NE(night.title().find(", night"), std::string::npos) << night.title();
  EXPECT_EQ(day.title().find("night"), std::string::npos);
  EXPECT_FALSE(night.steadyCategory.empty());
  // The night grid checks the night limits: its not-checked list no longer says otherwise.
  EXPECT_TRUE(std::none_of(night.notChecked.begin(), night.notChecked.end(),
                           [](const NotChecked& n) { return n.coveredBy == CoveredBy::Night; }));
  EXPECT_TRUE(std::any_of(day.notChecked.begin(), day.notChecked.end(),
                          [](const NotChecked& n) { return n.coveredBy == CoveredBy::Night; }));
}

INSTANTIATE_TEST_SUITE_P(UN, Night,
                         ::testing::Values(NightCase{"stop", "S2", false, 260, 730, 0.07},
                                           NightCase{"stop", "S2", true, 130, 365, 0.07},
                                           NightCase{"stop", "S4", false, 110, 160, 0.07},
                                           NightCase{"rear_position", "R2", false, 17, 42, 0.05},
                                           NightCase{"end_outline", "RM2", false, 17, 42, 0.05},
                                           NightCase{"direction_indicator", "2b", false, 500, 1000, 0.07},
                                           NightCase{"rear_fog", "F2", false, 300, 840, 0}));

TEST(NightCheck, FiveHundredCandelaPassesByDayFailsAtNight) {
  const Regulation day = load("UN-R148", "stop", "S2");
  const Regulation night = load("UN-R148", "stop", "S2", "night");
  double x, y;
  testing::insideChromaticity(day, x, y);
  IntensityGrid g = testing::passingGrid(day, x, y);
  ASSERT_TRUE(testing::setValue(g, {0, 0}, 500));
  EXPECT_EQ(checked(day, g).verdict, Verdict::Pass);
  EXPECT_EQ(checked(night, g).verdict, Verdict::Fail);
  // A field direction at 0.1 cd: below the day minimum 0.3, above the night minimum 0.07.
  IntensityGrid h = testing::passingGrid(night, x, y);
  ASSERT_TRUE(testing::setValue(h, {40, 15}, 0.1));
  EXPECT_EQ(checked(night, h).verdict, Verdict::Pass);
  EXPECT_EQ(checked(day, h).verdict, Verdict::Fail);
}

TEST(NightCheck, ConditionOnASteadyCategoryIsAnError) {
  auto a = loadWith("UN-R148", "stop", "S1", "night");
  ASSERT_FALSE(a.ok());
  const std::string m = a.error().toString();
  EXPECT_NE(m.find("un-r148_stop.yaml:"), std::string::npos) << m;
  EXPECT_NE(m.find("found condition 'night' for category 'S1'"), std::string::npos) << m;
  EXPECT_NE(m.find("expected no condition, or a variable category: S2, S4"), std::string::npos) << m;
  auto b = loadWith("SAE-J586", "stop", "1", "day");
  ASSERT_FALSE(b.ok());
  EXPECT_NE(b.error().toString().find("sae-j586_stop.yaml:"), std::string::npos) << b.error().toString();
  auto c = loadWith("UN-R148", "stop", "S2", "dusk");
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.error().message.find("found condition 'dusk'"), std::string::npos) << c.error().toString();
  EXPECT_NE(c.error().message.find("expected day or night"), std::string::npos) << c.error().toString();
}

TEST(FailedLamp, MinimaOnlyIgnoresEveryMaximumButNoMinimum) {
  for (const auto& reg : {load("UN-R148", "stop", "S1", "", true), load("SAE-J586", "stop", "1")}) {
    IntensityGrid g = testing::passingGrid(reg, 0.69, 0.30);
    for (auto* values : {&g.X, &g.Y, &g.Z})
      for (double& v : *values) v *= 100;  // far above every maximum, above every minimum
    const Regulation failed = minimaOnly(reg);
    EXPECT_EQ(checked(reg, g).verdict, Verdict::Fail) << reg.title();
    const Verdicts v = checked(failed, g);
    EXPECT_EQ(v.verdict, Verdict::Pass) << v.toString();
    EXPECT_EQ(v.color.verdict, Verdict::NotChecked);
    EXPECT_TRUE(std::none_of(v.rules.begin(), v.rules.end(),
                             [](const RuleResult& r) { return r.name == "maximum_everywhere"; }));
    EXPECT_NE(failed.title().find("with one lamp failed"), std::string::npos) << failed.title();
    // A point below its minimum still fails.
    IntensityGrid low = testing::passingGrid(reg, 0.69, 0.30);
    ASSERT_TRUE(testing::setValue(low, reg.points[0].at, 0.3 * reg.points[0].nominalMinCd));
    EXPECT_EQ(checked(failed, low).verdict, Verdict::Fail) << reg.title();
  }
}

// A UN rear lamp: stop S2 (day), tail R2, and the stop at night.
struct Lamp {
  std::vector<FunctionVerdicts> functions;
  RatioResult ratio;
};

Lamp unLamp() {
  Lamp l;
  for (const auto& [name, reg] : {std::pair{"stop", load("UN-R148", "stop", "S2", "day", true)},
                                  std::pair{"tail", load("UN-R148", "rear_position", "R2")},
                                  std::pair{"stop_night", load("UN-R148", "stop", "S2", "night")}}) {
    FunctionVerdicts f;
    f.name = name;
    f.verdicts = checked(reg, testing::passingGrid(reg, 0.69, 0.30));
    l.functions.push_back(f);
  }
  const Regulation& stop = l.functions[0].verdicts.regulation;
  l.functions[0].failedLamps = {{"left", checked(minimaOnly(stop), testing::passingGrid(stop, 0.69, 0.30))}};
  l.ratio.rule = "stop_to_position";
  l.ratio.numeratorName = "stop";
  l.ratio.denominatorName = "tail";
  l.ratio.verdict = Verdict::Pass;
  return l;
}

size_t count(const std::vector<NotChecked>& list, CoveredBy c) {
  return size_t(std::count_if(list.begin(), list.end(), [&](const NotChecked& n) { return n.coveredBy == c; }));
}

TEST(LampNotChecked, WhatTheLampCoversIsDropped) {
  Lamp l = unLamp();
  const LampVerdicts lamp = combineLamp(l.functions, {l.ratio});
  const auto& stop = lamp.functions[0];
  const auto& tail = lamp.functions[1];
  const auto& night = lamp.functions[2];
  EXPECT_EQ(stop.notChecked.size(), stop.verdicts.regulation.notChecked.size() - 3);
  for (auto c : {CoveredBy::Ratio, CoveredBy::Night, CoveredBy::FailedLamp}) EXPECT_EQ(count(stop.notChecked, c), 0u);
  // The tail: its ratio is checked; no night tail, no failed-lamp check: those remain.
  EXPECT_EQ(count(tail.notChecked, CoveredBy::Ratio), 0u);
  EXPECT_EQ(count(tail.notChecked, CoveredBy::Night), 1u);
  EXPECT_EQ(count(tail.notChecked, CoveredBy::FailedLamp), 1u);
  EXPECT_EQ(tail.notChecked.size(), tail.verdicts.regulation.notChecked.size() - 1);
  // The night stop is in no ratio result: its ratio entry remains.
  EXPECT_EQ(count(night.notChecked, CoveredBy::Ratio), 1u);
  // Without the ratio and the night function, the stop keeps those entries.
  const LampVerdicts alone = combineLamp({l.functions[0]}, {});
  EXPECT_EQ(count(alone.functions[0].notChecked, CoveredBy::Ratio), 1u);
  EXPECT_EQ(count(alone.functions[0].notChecked, CoveredBy::Night), 1u);
  EXPECT_EQ(count(alone.functions[0].notChecked, CoveredBy::FailedLamp), 0u);
}

TEST(LampVerdict, PassOnlyWhenEverythingPasses) {
  Lamp l = unLamp();
  const LampVerdicts pass = combineLamp(l.functions, {l.ratio});
  EXPECT_EQ(pass.verdict, Verdict::Pass);
  EXPECT_TRUE(allDecided(pass));
  RatioResult undecided = l.ratio;
  undecided.verdict = Verdict::Undecided;
  const LampVerdicts u = combineLamp(l.functions, {undecided});
  EXPECT_EQ(u.verdict, Verdict::Undecided);
  EXPECT_FALSE(allDecided(u));
  RatioResult failed = l.ratio;
  failed.verdict = Verdict::Fail;
  EXPECT_EQ(combineLamp(l.functions, {undecided, failed}).verdict, Verdict::Fail);
  // A failed-lamp check below its minimum fails the function and the lamp.
  const Regulation& stop = l.functions[0].verdicts.regulation;
  IntensityGrid low = testing::passingGrid(stop, 0.69, 0.30);
  testing::setValue(low, {0, 0}, 1);
  l.functions[0].failedLamps.push_back({"right", checked(minimaOnly(stop), low)});
  const LampVerdicts f = combineLamp(l.functions, {l.ratio});
  EXPECT_EQ(f.functions[0].verdict, Verdict::Fail);
  EXPECT_EQ(f.functions[1].verdict, Verdict::Pass);
  EXPECT_EQ(f.verdict, Verdict::Fail);
}

}  // namespace
}  // namespace lampyris::regulation
