// Acceptance 1: for every table in data/regulations (every standard, function, category and
// colour the files offer, plus the low-mounted, high-mounted and "D" variants where a file has
// them), hand-made grids with known verdicts: each limit just above, just below, on the limit,
// and undecided because of noise. The expectations follow from the definitions ("at least",
// "not more than", 95 % normal interval), not from the checker's code.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <set>

#include "grid_maker.h"
#include "lampyris/regulation/checker.h"

namespace lampyris::regulation {
namespace {

using testing::dataDir;
using testing::passingGrid;
using testing::setValue;
using testing::valueAt;

constexpr double kJust = 1e-3;   // "just above / below": 0.1 % off the limit
constexpr double kNoise = 0.01;  // 1 % relative noise: the 95 % half width is 1.96 %

std::vector<Request> allCases() {
  auto base = listRequests(dataDir());
  if (!base) return {};
  std::vector<Request> out;
  for (const auto& r : *base) {
    out.push_back(r);
    for (auto variant : {Mounting::Low, Mounting::High}) {
      Request v = r;
      v.mounting = variant;
      if (loadRegulation(v, dataDir()).ok()) out.push_back(v);
    }
    Request d = r;
    d.markedD = true;
    if (loadRegulation(d, dataDir()).ok()) out.push_back(d);
    Request left = r;  // a lamp whose outboard side is −H: the field mirrors
    left.outboardSign = -1;
    out.push_back(left);
  }
  return out;
}

std::string caseName(const ::testing::TestParamInfo<Request>& info) {
  const Request& r = info.param;
  std::string s = r.standard + "_" + r.function + "_" + (r.category.empty() ? "all" : r.category) + "_" + r.color;
  if (r.mounting == Mounting::Low) s += "_low";
  if (r.mounting == Mounting::High) s += "_high";
  if (r.markedD) s += "_D";
  if (r.outboardSign < 0) s += "_left";
  for (auto& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s + "_" + std::to_string(info.index);
}

class EveryTable : public ::testing::TestWithParam<Request> {
 protected:
  void SetUp() override {
    auto r = loadRegulation(GetParam(), dataDir());
    ASSERT_TRUE(r.ok()) << r.error().toString();
    reg = *r;
    testing::insideChromaticity(reg, x, y);
    base = passingGrid(reg, x, y);
  }
  Verdicts run(const IntensityGrid& g) {
    auto v = check(reg, g);
    EXPECT_TRUE(v.ok()) << v.error().toString();
    return v.ok() ? *v : Verdicts{};
  }
  // Group total as the checker should add it: the grid values at the group's points.
  double groupTotal(const IntensityGrid& g, int group) {
    double t = 0;
    for (int k : reg.groups[size_t(group)].points) t += valueAt(g, reg.points[size_t(k)].at);
    return t;
  }
  Regulation reg;
  IntensityGrid base;
  double x = 0, y = 0;
};

TEST_P(EveryTable, BaselinePassesAndCoversTheRequiredGrid) {
  ASSERT_FALSE(reg.points.empty() && !reg.hasField);
  const Verdicts v = run(base);
  EXPECT_EQ(v.verdict, Verdict::Pass) << v.toString();
  EXPECT_TRUE(allDecided(v));
  EXPECT_EQ(v.points.size(), reg.points.size());
  for (const auto& p : reg.points) EXPECT_LT(p.minCd, p.maxCd) << p.name << " in " << reg.title();
  // The coarsest grid requiredGrid() offers has a bin centred on every direction.
  const RequiredGrid req = requiredGrid(reg);
  IntensityGrid exact;
  exact.h = req.h;
  exact.v = req.v;
  exact.convention = reg.convention;
  exact.resize();
  int ih, iv;
  for (const auto& d : req.directions) EXPECT_TRUE(binCentredOn(exact, d, ih, iv)) << d.hDeg << ", " << d.vDeg;
}

TEST_P(EveryTable, EachPointMinimum) {
  for (size_t i = 0; i < reg.points.size(); ++i) {
    const TestPoint& p = reg.points[i];
    if (!(p.minCd > 0)) continue;
    SCOPED_TRACE(p.name + " min " + std::to_string(p.minCd));
    const bool groupExcuses = reg.pointRule == PointRule::GroupAlternative && p.group >= 0;
    struct Step {
      double value, noise;
      Verdict own;
    };
    for (const Step& s : {Step{p.minCd * (1 - kJust), 0, Verdict::Fail}, Step{p.minCd, 0, Verdict::Pass},
                          Step{p.minCd * (1 + kJust), 0, Verdict::Pass}, Step{p.minCd, kNoise, Verdict::Undecided},
                          Step{p.minCd * (1 + 3 * kNoise), kNoise, Verdict::Pass},
                          Step{p.minCd * (1 - 3 * kNoise), kNoise, Verdict::Fail}}) {
      IntensityGrid g = base;
      ASSERT_TRUE(setValue(g, p.at, s.value, s.noise));
      // The group (when it can excuse the point) still meets its total with the base values?
      Verdict expected = s.own;
      if (groupExcuses && s.own != Verdict::Pass &&
          groupTotal(g, p.group) >= 1.0001 * reg.groups[size_t(p.group)].minTotalCd)
        expected = Verdict::Pass;
      const Verdicts v = run(g);
      ASSERT_EQ(v.points.size(), reg.points.size());
      EXPECT_EQ(v.points[i].verdict, expected) << "value " << s.value << " noise " << s.noise << "\n" << v.toString();
      if (expected == Verdict::Fail) {
        EXPECT_EQ(v.verdict, Verdict::Fail);
      }
      if (expected == Verdict::Undecided) {
        EXPECT_NE(v.verdict, Verdict::Pass);
        EXPECT_FALSE(allDecided(v));
      }
      if (s.noise > 0 && !v.points[i].governedByMax) {  // 95 % normal half width of value / min − 1
        EXPECT_NEAR(v.points[i].marginHalfWidth, 1.959964 * s.noise * s.value / p.minCd, 1e-6);
      }
    }
  }
}

TEST_P(EveryTable, EachPointMaximum) {
  for (size_t i = 0; i < reg.points.size(); ++i) {
    const TestPoint& p = reg.points[i];
    if (!std::isfinite(p.maxCd)) continue;
    SCOPED_TRACE(p.name + " max " + std::to_string(p.maxCd));
    struct Step {
      double value, noise;
      Verdict own;
    };
    for (const Step& s : {Step{p.maxCd * (1 + kJust), 0, Verdict::Fail}, Step{p.maxCd, 0, Verdict::Pass},
                          Step{p.maxCd * (1 - kJust), 0, Verdict::Pass}, Step{p.maxCd, kNoise, Verdict::Undecided}}) {
      IntensityGrid g = base;
      ASSERT_TRUE(setValue(g, p.at, s.value, s.noise));
      const Verdicts v = run(g);
      EXPECT_EQ(v.points[i].verdict, s.own) << "value " << s.value << "\n" << v.toString();
      EXPECT_EQ(v.verdict, s.own == Verdict::Pass ? Verdict::Pass : s.own) << v.toString();
    }
  }
}

TEST_P(EveryTable, EachGroupTotal) {
  for (size_t gi = 0; gi < reg.groups.size(); ++gi) {
    const Group& grp = reg.groups[gi];
    SCOPED_TRACE("group " + grp.name);
    for (double factor : {1 - kJust, 1.0, 1 + kJust}) {
      IntensityGrid g = base;
      // Points in proportion to their nominal minima, the last one closing the total exactly.
      double nominal = 0;
      for (int k : grp.points) nominal += reg.points[size_t(k)].nominalMinCd;
      const double target = factor * grp.minTotalCd;
      for (int k : grp.points)
        setValue(g, reg.points[size_t(k)].at, reg.points[size_t(k)].nominalMinCd * target / nominal);
      const HV last = reg.points[size_t(grp.points.back())].at;
      for (int guard = 0; guard < 8 && groupTotal(g, int(gi)) != target; ++guard)
        setValue(g, last, valueAt(g, last) + (target - groupTotal(g, int(gi))));
      if (factor == 1.0) {
        ASSERT_EQ(groupTotal(g, int(gi)), target);
      }
      const Verdicts v = run(g);
      const Verdict expected = factor < 1 ? Verdict::Fail : Verdict::Pass;
      EXPECT_EQ(v.groups[gi].verdict, expected) << "total " << groupTotal(g, int(gi)) << "\n" << v.toString();
      EXPECT_EQ(v.verdict == Verdict::Fail, factor < 1) << v.toString();
      // On the limit with 1 % noise on each point: undecided.
      if (factor == 1.0) {
        for (int k : grp.points) setValue(g, reg.points[size_t(k)].at, valueAt(g, reg.points[size_t(k)].at), kNoise);
        const Verdicts n = run(g);
        EXPECT_EQ(n.groups[gi].verdict, Verdict::Undecided);
        double var = 0;  // root-sum-square of the points' σ, times z
        for (int k : grp.points) var += std::pow(kNoise * valueAt(g, reg.points[size_t(k)].at), 2);
        EXPECT_NEAR(n.groups[gi].halfWidthCd, 1.959964 * std::sqrt(var), 1e-6 * grp.minTotalCd);
        EXPECT_FALSE(allDecided(n));
      }
    }
  }
}

// The tables that state the rule, only: a table without one has nothing to test here, and a
// skip would hide inside this one-process suite.
std::vector<Request> casesWhere(bool (*holds)(const Regulation&)) {
  std::vector<Request> out;
  for (const Request& r : allCases()) {
    auto reg = loadRegulation(r, dataDir());
    if (!reg.ok() || holds(*reg)) out.push_back(r);  // a table that fails to load fails in SetUp
  }
  return out;
}

class TableWithField : public EveryTable {};
class TableWithMaximumEverywhere : public EveryTable {};

TEST_P(TableWithField, FieldOfVisibility) {
  // A field direction that is not a test point, so only the field rule sees it.
  HV at;
  bool found = false;
  for (const auto& d : reg.field.points) {
    bool isPoint = false;
    for (const auto& p : reg.points) isPoint = isPoint || (p.at.hDeg == d.hDeg && p.at.vDeg == d.vDeg);
    if (!isPoint) {
      at = d;
      found = true;
      break;
    }
  }
  ASSERT_TRUE(found);
  const double f = reg.field.minCd;
  struct Step {
    double value, noise;
    Verdict expected;
  };
  for (const Step& s : {Step{f * (1 - kJust), 0, Verdict::Fail}, Step{f, 0, Verdict::Pass},
                        Step{f * (1 + kJust), 0, Verdict::Pass}, Step{f, kNoise, Verdict::Undecided}}) {
    IntensityGrid g = base;
    ASSERT_TRUE(setValue(g, at, s.value, s.noise));
    const Verdicts v = run(g);
    ASSERT_FALSE(v.rules.empty());
    EXPECT_EQ(v.rules[0].name, "field_of_visibility");
    EXPECT_EQ(v.rules[0].verdict, s.expected) << s.value;
    EXPECT_EQ(v.rules[0].worst.hDeg, at.hDeg);
    EXPECT_EQ(v.rules[0].worst.vDeg, at.vDeg);
  }
  // The field lies on the outboard side given by the request: its widest reach is outboard.
  double reachPlus = 0, reachMinus = 0;
  for (const auto& d : reg.field.points) {
    reachPlus = std::max(reachPlus, d.hDeg);
    reachMinus = std::max(reachMinus, -d.hDeg);
  }
  if (reachPlus != reachMinus) {
    EXPECT_EQ(reachPlus > reachMinus, reg.request.outboardSign > 0);
  }
}

TEST_P(TableWithMaximumEverywhere, MaximumInEveryDirection) {
  // The grid's corner bin is neither a test point nor a field direction.
  const HV at{base.h.at(0), base.v.at(0)};
  double limit = INFINITY;
  for (const auto& b : reg.maxEverywhere)
    if (at.vDeg >= b.vMinDeg && at.vDeg <= b.vMaxDeg) {
      limit = b.maxCd;
      break;
    }
  ASSERT_TRUE(std::isfinite(limit));
  struct Step {
    double value, noise;
    Verdict expected;
  };
  for (const Step& s : {Step{limit * (1 + kJust), 0, Verdict::Fail}, Step{limit, 0, Verdict::Pass},
                        Step{limit * (1 - kJust), 0, Verdict::Pass}, Step{limit, kNoise, Verdict::Undecided}}) {
    IntensityGrid g = base;
    ASSERT_TRUE(setValue(g, at, s.value, s.noise));
    const Verdicts v = run(g);
    const RuleResult& r = v.rules.back();
    EXPECT_EQ(r.name, "maximum_everywhere");
    EXPECT_EQ(r.verdict, s.expected) << s.value;
    EXPECT_EQ(v.verdict, s.expected);
  }
}

INSTANTIATE_TEST_SUITE_P(DataFiles, EveryTable, ::testing::ValuesIn(allCases()), caseName);
INSTANTIATE_TEST_SUITE_P(DataFiles, TableWithField,
                         ::testing::ValuesIn(casesWhere([](const Regulation& r) { return r.hasField; })), caseName);
INSTANTIATE_TEST_SUITE_P(DataFiles, TableWithMaximumEverywhere,
                         ::testing::ValuesIn(casesWhere([](const Regulation& r) { return !r.maxEverywhere.empty(); })),
                         caseName);

TEST(EveryTableList, CoversEveryFileAndFunction) {
  auto list = listRequests(dataDir());
  ASSERT_TRUE(list.ok()) << list.error().toString();
  // 10 requirement files; every UN function of the brief and the four US tables.
  std::set<std::string> seen;
  for (const auto& r : *list) seen.insert(r.standard + " " + r.function);
  for (const char* want :
       {"UN-R148 rear_position", "UN-R148 front_position", "UN-R148 end_outline", "UN-R148 parking", "UN-R148 stop",
        "UN-R148 direction_indicator", "UN-R148 reversing", "UN-R148 rear_fog", "SAE-J585 tail", "SAE-J586 stop",
        "SAE-J586 high_mounted_stop", "SAE-J588 turn", "FMVSS-108 parking", "FMVSS-108 backup"})
    EXPECT_TRUE(seen.count(want)) << want;
  EXPECT_GE(list->size(), 50u);
}

}  // namespace
}  // namespace lampyris::regulation
