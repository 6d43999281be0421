// Every analytic model through the shared checks (one line each), plus each model's own
// independent answer: closed-form albedos, normalisation of D, Fresnel limits.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "bsdf_checks.h"
#include "lampyris/bsdf/analytic.h"
#include "lampyris/bsdf/fresnel.h"
#include "lampyris/bsdf/models.h"
#include "lampyris/core/rng.h"
#include "lampyris/core/sampling.h"

namespace lampyris {
namespace {

constexpr double kPi = std::numbers::pi;

struct ModelCase {
  std::string name;
  std::function<std::unique_ptr<Bsdf>()> make;
  BsdfCheckSpec spec;
};

BsdfCheckSpec smooth() { return {{0, 30, 60, 85, 89}, true, false}; }
BsdfCheckSpec glossy() { return {{0, 30, 60, 85}, true, false}; }
BsdfCheckSpec twoSided() { return {{0, 30, 60, 85}, false, true}; }

std::vector<std::pair<double, std::unique_ptr<Bsdf>>> lambertPlusAbg() {
  std::vector<std::pair<double, std::unique_ptr<Bsdf>>> parts;
  parts.emplace_back(1.0, makeLambertReflection(Spectrum::constant(0.3)));
  parts.emplace_back(1.0, makeAbg(0.02, 0.02, 2.0, 0.2));
  return parts;
}

std::vector<std::pair<double, std::unique_ptr<Bsdf>>> lambertPlusGgx() {
  std::vector<std::pair<double, std::unique_ptr<Bsdf>>> parts;
  parts.emplace_back(0.5, makeLambertReflection(Spectrum::constant(0.9)));
  parts.emplace_back(1.0, makeGgxDielectricReflection(0.2, Spectrum::constant(1.5)));
  return parts;
}

// Adding a model to the suite is one line here.
const std::vector<ModelCase>& modelCases() {
  static const std::vector<ModelCase> cases = {
      {"LambertReflection", [] { return makeLambertReflection(Spectrum::constant(0.8)); }, smooth()},
      {"LambertTransmission",
       [] { return makeLambertTransmission(Spectrum::constant(0.7)); },
       {{0, 30, 60, 85, 89}, false, true}},
      {"AbgBroad", [] { return makeAbg(0.05, 0.1, 2.0, 0.0); }, glossy()},
      {"AbgPeakedWithSpecular", [] { return makeAbg(0.002, 0.001, 1.5, 0.5); }, glossy()},
      {"AbgSteep", [] { return makeAbg(0.0005, 0.0002, 2.6, 0.1); }, glossy()},
      {"GgxConductorRough", [] { return makeGgxConductor(0.5, Spectrum::constant(0.9)); }, glossy()},
      {"GgxConductorGlossy", [] { return makeGgxConductor(0.15, Spectrum::constant(0.6)); }, glossy()},
      {"GgxDielectricReflection", [] { return makeGgxDielectricReflection(0.3, Spectrum::constant(1.5)); }, glossy()},
      {"RoughDielectric", [] { return makeRoughDielectric(0.3, Spectrum::constant(1.5)); }, twoSided()},
      {"RoughDielectricGlossy", [] { return makeRoughDielectric(0.12, Spectrum::constant(1.49)); }, twoSided()},
      {"MixtureLambertAbg", [] { return makeMixture(lambertPlusAbg()); }, glossy()},
      {"MixtureLambertGgxSelection",
       [] {
         return makeMixture(lambertPlusGgx(), {0.3, 0.7});
       },
       glossy()},
  };
  return cases;
}

class AnalyticModel : public ::testing::TestWithParam<ModelCase> {};

TEST_P(AnalyticModel, SamplingEnergyReciprocity) {
  const auto bsdf = GetParam().make();
  checkBsdf(*bsdf, GetParam().spec);
}

std::string caseName(const ::testing::TestParamInfo<ModelCase>& c) { return c.param.name; }
INSTANTIATE_TEST_SUITE_P(All, AnalyticModel, ::testing::ValuesIn(modelCases()), caseName);

// ABg with g = 2 at normal incidence: ∫_disk A/(B + r²) dβ = πA ln(1 + 1/B), plus the mirror.
TEST(Abg, AlbedoMatchesClosedFormAtNormalIncidence) {
  const double A = 0.02, B = 0.05, specular = 0.3;
  const auto abg = makeAbg(A, B, 2.0, specular);
  const auto f = testing::whiteFurnace(*abg, {0, 0, 1}, 400000);
  const double exact = kPi * A * std::log(1 + 1 / B) + specular;
  EXPECT_NEAR(f.albedo, exact, 4 * f.standardError) << f.toString() << " exact " << exact;
}

TEST(Abg, ValueIsTheDesignFormula) {
  const auto abg = makeAbg(0.1, 0.01, 1.7, 0.0);
  const Vec3d wo = testing::incidentDirection(40), wi = normalize(Vec3d{-0.3, 0.2, 0.8});
  const double dx = wi.x + wo.x, dy = wi.y + wo.y;  // β − β0 with β0 = −(wo.x, wo.y)
  const double expected = 0.1 / (0.01 + std::pow(std::hypot(dx, dy), 1.7));
  EXPECT_NEAR(abg->eval(wo, wi, 550, TransportMode::Radiance), expected, 1e-12 * expected);
}

// ∫ D(h) cos θh dω = 1 (the projected microfacet area is the macro surface), by quadrature.
TEST(Ggx, DistributionIsNormalised) {
  for (double alpha : {0.05, 0.2, 0.7}) {
    const int n = 20000;
    double sum = 0;
    for (int i = 0; i < n; ++i) {  // midpoint in θ, with θ² spacing to resolve small alpha
      const double t0 = std::pow(double(i) / n, 2) * kPi / 2, t1 = std::pow(double(i + 1) / n, 2) * kPi / 2;
      const double t = 0.5 * (t0 + t1);
      sum += analytic::ggxD(alpha, std::cos(t)) * std::cos(t) * std::sin(t) * (t1 - t0) * 2 * kPi;
    }
    EXPECT_NEAR(sum, 1.0, 2e-4) << "alpha " << alpha;
  }
}

// Heitz's weak white furnace: with F = 1 and G1(wo) in place of G2, ∫ D G1 / (4 cos θo) dωi = 1
// exactly, wi over the whole sphere since reflections off steep facets may point below the
// horizon (quadrature over wi here). The full model, with G2 ≤ G1, reflects less, and nearly
// everything when smooth.
TEST(Ggx, WeakWhiteFurnaceIsOneAndFullAlbedoBelow) {
  for (double alpha : {0.2, 0.8}) {
    for (double theta : {0.0, 40.0, 75.0}) {
      const Vec3d wo = testing::incidentDirection(theta);
      const int nt = 4000, np = 400;
      double weak = 0;
      for (int i = 0; i < nt; ++i)
        for (int j = 0; j < np; ++j) {
          const double t = (i + 0.5) / nt * kPi, p = (j + 0.5) / np * 2 * kPi;
          const Vec3d wi{std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t)};
          const Vec3d h = normalize(wo + wi);
          if (dot(wo, h) <= 0) continue;
          weak += analytic::ggxD(alpha, h.z) * analytic::ggxG1(alpha, wo.z) / (4 * wo.z) * std::sin(t) * (kPi / nt) *
                  (2 * kPi / np);
        }
      EXPECT_NEAR(weak, 1.0, 3e-3) << "alpha " << alpha << " theta " << theta;
      const auto full = testing::whiteFurnace(*makeGgxConductor(alpha, Spectrum::constant(1.0)), wo);
      EXPECT_LT(full.albedo, weak) << full.toString();
      if (alpha < 0.3 && theta < 60) {
        EXPECT_GT(full.albedo, 0.9) << full.toString();
      }
    }
  }
}

// A nearly smooth rough dielectric reflects the Fresnel fraction of the incident flux.
TEST(RoughDielectric, NearlySmoothReflectsTheFresnelFraction) {
  const auto d = makeRoughDielectric(0.005, Spectrum::constant(1.5));
  for (double theta : {0.0, 45.0, 70.0}) {
    const Vec3d wo = testing::incidentDirection(theta);
    Rng rng(5, 0, 0);
    double reflected = 0, transmitted = 0;
    const int n = 200000;
    for (int k = 0; k < n; ++k) {
      const auto s = d->sample(wo, 550, rng.uniform(), rng.uniform(), rng.uniform(), TransportMode::Importance);
      if (!s) continue;
      (s->flags & kReflection ? reflected : transmitted) += s->weight / n;
    }
    const double F = fresnelDielectric(std::cos(theta * kPi / 180), 1.5);
    EXPECT_NEAR(reflected, F, 0.01 + 0.02 * F) << "theta " << theta;
    EXPECT_NEAR(reflected + transmitted, 1.0, 0.01) << "theta " << theta;
  }
}

TEST(Mixture, IsTheWeightedSum) {
  const auto m = makeMixture(lambertPlusAbg());
  const auto l = makeLambertReflection(Spectrum::constant(0.3));
  const auto a = makeAbg(0.02, 0.02, 2.0, 0.2);
  const Vec3d wo = testing::incidentDirection(20), wi = normalize(Vec3d{-0.4, 0.1, 0.9});
  const double expected = l->eval(wo, wi, 550, TransportMode::Radiance) + a->eval(wo, wi, 550, TransportMode::Radiance);
  EXPECT_NEAR(m->eval(wo, wi, 550, TransportMode::Radiance), expected, 1e-14);
  // Energy: Lambert 0.3 + ABg at normal incidence (g = 2 closed form) + its mirror 0.2.
  const auto f = testing::whiteFurnace(*m, {0, 0, 1}, 400000);
  const double exact = 0.3 + kPi * 0.02 * std::log(1 + 1 / 0.02) + 0.2;
  EXPECT_NEAR(f.albedo, exact, 4 * f.standardError) << f.toString();
}

// Delta lobes: the smooth dielectric picks reflection with the Fresnel probability computed
// here from the s and p amplitudes with Snell's law, and its directions obey both laws.
TEST(SmoothModels, DeltaLobesFollowFresnelAndSnell) {
  const double n = 1.5;
  const auto d = makeSmoothDielectric(Spectrum::constant(n));
  const auto mirror = makeMirror(Spectrum::constant(0.9));
  const double threshold = sidakThreshold(0.01, 5);
  for (double theta : {0.0, 30.0, 60.0, 85.0, 89.0}) {
    const double ti = theta * kPi / 180, tt = std::asin(std::sin(ti) / n);
    const double rs = std::sin(ti - tt) / std::sin(ti + tt), rp = std::tan(ti - tt) / std::tan(ti + tt);
    const double R = theta == 0 ? std::pow((n - 1) / (n + 1), 2) : 0.5 * (rs * rs + rp * rp);
    const Vec3d wo = testing::incidentDirection(theta);
    const auto r = testing::deltaLobeTest(*d, wo, R, 1 - R);
    EXPECT_GT(r.pValue, threshold) << "theta " << theta << " " << r.toString() << " R " << R;
    EXPECT_NEAR(r.reflectedDirection.x, -wo.x, 1e-12);
    EXPECT_NEAR(r.reflectedDirection.z, wo.z, 1e-12);
    EXPECT_NEAR(std::hypot(r.transmittedDirection.x, r.transmittedDirection.y) * n, std::sin(ti), 1e-9);
    const auto m = testing::deltaLobeTest(*mirror, wo, 1.0, 0.0);
    EXPECT_EQ(m.reflected, 1.0);
    EXPECT_NEAR(m.reflectedDirection.x, -wo.x, 1e-12);
  }
}

// The harness itself: a sampler that lies about its pdf must fail the chi-square test.
TEST(ChiSquareHarness, DetectsAWrongSampler) {
  class Liar final : public Bsdf {
   public:
    double eval(const Vec3d&, const Vec3d& wi, double, TransportMode) const override { return wi.z > 0 ? 1 / kPi : 0; }
    std::optional<BsdfSample> sample(const Vec3d&, double, double, double u1, double u2, TransportMode) const override {
      const Vec3d wi = sampleCosineHemisphere(u1 * u1, u2);  // skewed toward the normal
      return BsdfSample{wi, 1, wi.z / kPi, kReflection | kDiffuse, 1};
    }
    double pdf(const Vec3d&, const Vec3d& wi, double, TransportMode) const override {
      return wi.z > 0 ? wi.z / kPi : 0;
    }
    unsigned flags() const override { return kReflection | kDiffuse; }
    std::string toString() const override { return "Liar"; }
  };
  const auto r = testing::chiSquareSamplingTest(Liar{}, {0, 0, 1});
  EXPECT_LT(r.pValue, 1e-6) << r.toString();
}

}  // namespace
}  // namespace lampyris
