// Ratio rules between two functions of one lamp: the UN R148 5:1 field and the FMVSS 108 5 / 3
// points as read from the data files, the verdict on D = numerator − k·denominator with the σ
// the caller gives, the worst direction and margin, the errors, and which functions pair.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "grid_maker.h"
#include "lampyris/regulation/ratio.h"

namespace lampyris::regulation {
namespace {

using testing::dataDir;

Regulation load(const std::string& standard, const std::string& function, const std::string& category) {
  auto r = loadRegulation({standard, function, category, ""}, dataDir());
  EXPECT_TRUE(r.ok()) << r.error().toString();
  return r.ok() ? *r : Regulation{};
}

// A grid of `reg`'s shape whose every bin holds `cd(h, v)`, with the given relative noise.
template <typename F>
IntensityGrid gridOf(const Regulation& reg, F cd, double relNoise = 0) {
  IntensityGrid g = testing::passingGrid(reg, 0.69, 0.30);
  for (int iv = 0; iv < g.v.count(); ++iv)
    for (int ih = 0; ih < g.h.count(); ++ih)
      testing::setValue(g, {g.h.at(ih), g.v.at(iv)}, cd(g.h.at(ih), g.v.at(iv)), relNoise);
  return g;
}

// D = num − k·den exactly, with σ_D = sigma(num, den, k) (what the tracer would give from its
// photons); counts the calls.
struct Difference {
  const IntensityGrid *num, *den;
  std::function<double(double, double, double)> sigma;
  std::shared_ptr<std::vector<double>> calls = std::make_shared<std::vector<double>>();
  std::vector<BinEstimate> operator()(double k) const {
    calls->push_back(k);
    std::vector<BinEstimate> out(num->Y.size());
    for (size_t i = 0; i < out.size(); ++i) out[i] = {num->Y[i] - k * den->Y[i], sigma(num->Y[i], den->Y[i], k)};
    return out;
  }
};

double denominatorCd(double h, double v) { return 2 + 0.1 * std::abs(h) + 0.05 * (v + 20); }
bool inUnField(double h, double v) { return std::abs(h) <= 10 + 1e-9 && std::abs(v) <= 5 + 1e-9; }

TEST(RatioRules, ReadFromTheFilesWithTheirCitation) {
  const Regulation stop = load("UN-R148", "stop", "S1");
  ASSERT_EQ(stop.ratios.size(), 1u);
  const RatioRule& r = stop.ratios[0];
  ASSERT_TRUE(r.field.has_value());
  EXPECT_EQ(r.field->minRatio, 5);
  EXPECT_EQ(r.field->hMinDeg, -10);
  EXPECT_EQ(r.field->hMaxDeg, 10);
  EXPECT_EQ(r.field->vMinDeg, -5);
  EXPECT_EQ(r.field->vMaxDeg, 5);
  EXPECT_EQ(r.numeratorFunction, "stop");
  EXPECT_EQ(r.denominatorFunctions, (std::vector<std::string>{"rear_position", "end_outline"}));
  EXPECT_NE(r.description.find("4.8.3.5"), std::string::npos) << r.description;
  EXPECT_EQ(r.status, "S");
  // The SAE stop table: 19 points, 5 at the four central ones, 3 at the 15 others.
  const Regulation sae = load("SAE-J586", "stop", "1");
  ASSERT_EQ(sae.ratios.size(), 1u);
  ASSERT_EQ(sae.ratios[0].points.size(), 19u);
  int fives = 0;
  for (const auto& p : sae.ratios[0].points) {
    const bool central = p.name == "5U-V" || p.name == "H-5L" || p.name == "H-V" || p.name == "H-5R";
    EXPECT_EQ(p.minRatio, central ? 5 : 3) << p.name;
    fives += central;
  }
  EXPECT_EQ(fives, 4);
  EXPECT_NE(sae.ratios[0].description.find("S7.3.12.1"), std::string::npos);
  // The rear turn ratio applies to the rear categories only.
  EXPECT_EQ(load("SAE-J588", "turn", "rear_2").ratios.size(), 1u);
  EXPECT_TRUE(load("SAE-J588", "turn", "front_1").ratios.empty());
  EXPECT_TRUE(load("UN-R148", "rear_position", "R1").ratios.empty());
}

struct FieldCase {
  const char* name;
  double factor;      // numerator / denominator inside the field
  double sigmaOfDen;  // σ_D as a fraction of the denominator
  Verdict verdict;
  int failed, undecided;
};

class UnField : public ::testing::TestWithParam<FieldCase> {};

TEST_P(UnField, EitherSideOfFiveToOne) {
  const FieldCase& c = GetParam();
  const Regulation stop = load("UN-R148", "stop", "S1");
  // Outside the field the ratio is 1: it must not count.
  const IntensityGrid den = gridOf(stop, denominatorCd);
  const IntensityGrid num =
      gridOf(stop, [&](double h, double v) { return (inUnField(h, v) ? c.factor : 1.0) * denominatorCd(h, v); });
  Difference d{&num, &den, [&](double, double m, double) { return c.sigmaOfDen * m; }};
  auto r = checkRatio(stop.ratios[0], num, den, d);
  ASSERT_TRUE(r.ok()) << r.error().toString();
  EXPECT_EQ(r->directions, 15);  // H −10..10 × V −5..5 every 5 deg
  EXPECT_EQ(r->verdict, c.verdict) << r->toString();
  EXPECT_EQ(r->failed, c.failed);
  EXPECT_EQ(r->undecided, c.undecided);
  EXPECT_NEAR(r->ratio, c.factor, 1e-12);
  EXPECT_NEAR(r->margin, c.factor / 5 - 1, 1e-12);
  EXPECT_EQ(r->requiredRatio, 5);
  // The worst direction: the smallest denominator in the field (all ratios equal: the first).
  EXPECT_NEAR(r->denominatorCd, denominatorCd(r->worst.hDeg, r->worst.vDeg), 1e-12);
  EXPECT_NEAR(r->marginHalfWidth, 1.959963985 * c.sigmaOfDen / 5, 1e-8);
}

INSTANTIATE_TEST_SUITE_P(Ratio, UnField,
                         ::testing::Values(FieldCase{"above_sigma_small", 5.05, 1e-4, Verdict::Pass, 0, 0},
                                           FieldCase{"below_sigma_small", 4.95, 1e-4, Verdict::Fail, 15, 0},
                                           // D = 0.05·den, z·σ_D = 1.96 × 0.05·den: the interval straddles 0
                                           FieldCase{"above_sigma_straddles", 5.05, 0.05, Verdict::Undecided, 0, 15},
                                           FieldCase{"below_sigma_straddles", 4.95, 0.05, Verdict::Undecided, 0, 15},
                                           FieldCase{"exact_no_noise", 5.0, 0, Verdict::Pass, 0, 0}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(Ratio, OneDirectionBelowIsTheWorstAndFails) {
  const Regulation stop = load("UN-R148", "stop", "S1");
  const IntensityGrid den = gridOf(stop, denominatorCd);
  const IntensityGrid num = gridOf(stop, [](double h, double v) {
    return (h == 5 && v == -5 ? 4.95 : inUnField(h, v) ? 6.0 : 0.5) * denominatorCd(h, v);
  });
  Difference d{&num, &den, [](double, double, double) { return 1e-6; }};
  auto r = checkRatio(stop.ratios[0], num, den, d).value();
  EXPECT_EQ(r.verdict, Verdict::Fail);
  EXPECT_EQ(r.failed, 1);
  EXPECT_EQ(r.worst.hDeg, 5);
  EXPECT_EQ(r.worst.vDeg, -5);
  EXPECT_NEAR(r.numeratorCd, 4.95 * denominatorCd(5, -5), 1e-12);
  EXPECT_NEAR(r.margin, -0.01, 1e-12);
}

TEST(Ratio, TheCallersSigmaDecidesNotTheBinsNoise) {
  // Each grid alone is 30 % noisy, but the two are the same photons: σ_D is small.
  const Regulation stop = load("UN-R148", "stop", "S1");
  const IntensityGrid den = gridOf(stop, denominatorCd, 0.3);
  const IntensityGrid num = gridOf(
      stop, [](double h, double v) { return 5.2 * denominatorCd(h, v); }, 0.3);
  Difference small{&num, &den, [](double, double m, double) { return 0.01 * m; }};
  auto a = checkRatio(stop.ratios[0], num, den, small).value();
  EXPECT_EQ(a.verdict, Verdict::Pass);
  // D = 0.2·den; σ_D = 0.11·den: 0.2 − 1.96 × 0.11 < 0 < 0.2 + …: undecided.
  Difference large{&num, &den, [](double, double m, double) { return 0.11 * m; }};
  EXPECT_EQ(checkRatio(stop.ratios[0], num, den, large)->verdict, Verdict::Undecided);
  // An unknown σ_D is undecided, never a pass.
  Difference unknown{&num, &den, [](double, double, double) { return INFINITY; }};
  EXPECT_EQ(checkRatio(stop.ratios[0], num, den, unknown)->verdict, Verdict::Undecided);
  // Student t with the grids' degrees of freedom: 9 dof, t = 2.262.
  IntensityGrid num9 = num, den9 = den;
  num9.noiseDof = den9.noiseDof = 9;
  Difference nine{&num9, &den9, [](double, double m, double) { return 0.2 / 2.2 * m; }};  // D / σ = 2.2 < 2.262
  auto b = checkRatio(stop.ratios[0], num9, den9, nine).value();
  EXPECT_NEAR(b.z, 2.262157, 1e-5);
  EXPECT_EQ(b.verdict, Verdict::Undecided);
  num9.noiseDof = den9.noiseDof = INFINITY;  // 2.2 > 1.96
  EXPECT_EQ(checkRatio(stop.ratios[0], num9, den9, nine)->verdict, Verdict::Pass);
}

TEST(Ratio, SaeFiveAtTheCentreThreeElsewhere) {
  const Regulation stop = load("SAE-J586", "stop", "1");
  const IntensityGrid den = gridOf(stop, denominatorCd);
  // 4 × the taillamp everywhere: fails the four points that need 5, passes the 15 that need 3.
  const IntensityGrid four = gridOf(stop, [](double h, double v) { return 4 * denominatorCd(h, v); });
  Difference d4{&four, &den, [](double, double, double) { return 1e-6; }};
  auto a = checkRatio(stop.ratios[0], four, den, d4).value();
  EXPECT_EQ(a.directions, 19);
  EXPECT_EQ(a.failed, 4);
  EXPECT_EQ(a.verdict, Verdict::Fail);
  EXPECT_EQ(a.requiredRatio, 5);
  EXPECT_TRUE((std::set<std::string>{"5U-V", "H-5L", "H-V", "H-5R"}).count(a.worstName)) << a.worstName;
  EXPECT_EQ(std::set<double>(d4.calls->begin(), d4.calls->end()), (std::set<double>{3, 5}));
  EXPECT_EQ(d4.calls->size(), 2u);  // once per distinct ratio
  // 5.1 × everywhere but 2.9 × at 10U-5L (ratio 3 there): one failure, at that point.
  const IntensityGrid one =
      gridOf(stop, [](double h, double v) { return (h == -5 && v == 10 ? 2.9 : 5.1) * denominatorCd(h, v); });
  Difference d1{&one, &den, [](double, double, double) { return 1e-6; }};
  auto b = checkRatio(stop.ratios[0], one, den, d1).value();
  EXPECT_EQ(b.failed, 1);
  EXPECT_EQ(b.worstName, "10U-5L");
  EXPECT_EQ(b.requiredRatio, 3);
  EXPECT_NEAR(b.ratio, 2.9, 1e-12);
  EXPECT_NEAR(b.margin, 2.9 / 3 - 1, 1e-12);
}

TEST(Ratio, ZeroDenominatorPasses) {
  const Regulation stop = load("UN-R148", "stop", "S1");
  const IntensityGrid den = gridOf(stop, [](double, double) { return 0.0; });
  const IntensityGrid num = gridOf(stop, [](double, double) { return 0.0; });
  Difference d{&num, &den, [](double, double, double) { return 0.0; }};
  auto r = checkRatio(stop.ratios[0], num, den, d).value();
  EXPECT_EQ(r.verdict, Verdict::Pass);
  EXPECT_FALSE(std::isfinite(r.margin));
}

TEST(Ratio, ErrorsAreNotVerdicts) {
  const Regulation stop = load("SAE-J586", "stop", "1");
  const RatioRule& rule = stop.ratios[0];
  const IntensityGrid den = gridOf(stop, denominatorCd);
  const IntensityGrid num = gridOf(stop, [](double h, double v) { return 6 * denominatorCd(h, v); });
  Difference d{&num, &den, [](double, double, double) { return 0.0; }};
  IntensityGrid horizontal = num;
  horizontal.convention = AngleConvention::HorizontalPolar;
  auto a = checkRatio(rule, horizontal, den, d);
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.error().message.find("expected vertical_polar"), std::string::npos) << a.error().toString();
  // A grid shifted by half a step: no bin centred on the points, and not the other's shape.
  IntensityGrid shifted = num;
  shifted.h.start += 2.5;
  shifted.h.stop += 2.5;
  auto b = checkRatio(rule, shifted, den, d);
  ASSERT_FALSE(b.ok());
  EXPECT_NE(b.error().message.find("different shape"), std::string::npos) << b.error().toString();
  IntensityGrid shiftedDen = den;
  shiftedDen.h = shifted.h;
  Difference ds{&shifted, &shiftedDen, [](double, double, double) { return 0.0; }};
  auto c = checkRatio(rule, shifted, shiftedDen, ds);
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.error().message.find("found no bin centred on test point"), std::string::npos) << c.error().toString();
  auto e = checkRatio(rule, num, den, [](double) { return std::vector<BinEstimate>(3); });
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.error().message.find("difference grid of 3 bins"), std::string::npos) << e.error().toString();
}

TEST(RatioPairs, OnlyTheFunctionsARuleNames) {
  const std::vector<LampFunction> un{{"stop", load("UN-R148", "stop", "S1")},
                                     {"tail", load("UN-R148", "rear_position", "R1")},
                                     {"turn", load("UN-R148", "direction_indicator", "2a")},
                                     {"us_tail", load("SAE-J585", "tail", "1")}};
  const auto p = findRatioPairs(un);
  ASSERT_EQ(p.size(), 1u);  // UN stop with UN position; not with the SAE taillamp
  EXPECT_EQ(p[0].numerator, 0u);
  EXPECT_EQ(p[0].denominator, 1u);
  EXPECT_EQ(p[0].rule.name, "stop_to_position");
  const std::vector<LampFunction> us{{"stop", load("SAE-J586", "stop", "2")},
                                     {"turn", load("SAE-J588", "turn", "rear_2")},
                                     {"tail", load("SAE-J585", "tail", "2")},
                                     {"un_tail", load("UN-R148", "rear_position", "R1")}};
  const auto q = findRatioPairs(us);
  ASSERT_EQ(q.size(), 2u);
  EXPECT_EQ(q[0].rule.name, "stop_to_tail");
  EXPECT_EQ(q[0].denominator, 2u);
  EXPECT_EQ(q[1].rule.name, "rear_turn_to_tail");
  EXPECT_EQ(q[1].numerator, 1u);
  EXPECT_EQ(q[1].denominator, 2u);
}

}  // namespace
}  // namespace lampyris::regulation
