// Every emission profile through the chi-square harness (core/chi_square.h): its draws follow
// pdf(), each draw's weight is density/pdf, pdf and density integrate to 1, and the mean weight
// is 1 (a source's photons carry its flux). Profiles: Lambertian, tabulated functions (narrow,
// asymmetric with a back lobe) and a real IES file through the scene loader.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>
#include <numbers>

#include "lampyris/core/chi_square.h"
#include "lampyris/core/statistics.h"
#include "lampyris/scene/emission.h"
#include "scene_files.h"

namespace lampyris {
namespace {

constexpr double kPi = std::numbers::pi;

struct ProfileCase {
  std::string name;
  std::function<std::shared_ptr<const EmissionProfile>()> make;
  bool exactNormalisation;  // ∫ I dΩ known in closed form: the mean weight is exactly 1
  friend void PrintTo(const ProfileCase& c, std::ostream* os) { *os << c.name; }
};

std::shared_ptr<const EmissionProfile> iesProfile() {
  const std::string ies = std::string(LAMPYRIS_TEST_DATA_DIR) + "/real/photometry/comet.ies";
  const auto scene = testing::loadInlineScene(
      testing::testDir("emission_ies"),
      "version: 1\nsources:\n  - {name: lum, position: [0, 0, 0], axis: [0, 0, 1], emitter_mm: [0, 0], flux_lm: 1,\n"
      "     distribution: {ies: " +
          ies + "}, spectrum: {blackbody_k: 3000}}\n");
  return scene ? scene->sources.at(0).profile : nullptr;
}

const std::vector<ProfileCase>& profileCases() {
  static const std::vector<ProfileCase> cases = {
      {"lambertian", [] { return makeLambertianProfile(); }, true},
      {"cos4",
       [] {
         return std::make_shared<TabulatedProfile>([](const Vec3d& d) { return d.z > 0 ? std::pow(d.z, 4) : 0.0; },
                                                   "cos^4", 2 * kPi / 5);
       },
       true},
      // Tilted toward +x with a back lobe of 10 %: ∫ = π (front) + 0.1 π (back), the tilt integrates to 0.
      {"asymmetric",
       [] {
         return std::make_shared<TabulatedProfile>(
             [](const Vec3d& d) { return d.z > 0 ? d.z * (1 + 0.6 * d.x) : -0.1 * d.z; }, "asymmetric", 1.1 * kPi);
       },
       true},
      {"comet_ies", iesProfile, false},
  };
  return cases;
}

testing::SamplerUnderTest profileSampler(const EmissionProfile& p) {
  return {p.toString(), testing::sphereDomain(),
          [&p](Rng& rng) -> std::optional<testing::ChiSquareDraw> {
            double weight = 0;
            const double u1 = rng.uniform(), u2 = rng.uniform();
            const Vec3d d = p.sample(u1, u2, &weight);
            return testing::ChiSquareDraw{d, testing::kNotReported, weight};
          },
          [&p](const Vec3d& d) { return p.pdf(d); }, [&p](const Vec3d& d) { return p.density(d) / p.pdf(d); }};
}

class EveryProfile : public ::testing::TestWithParam<ProfileCase> {};

// Family-wise significance 1 % over the profiles (Šidák).
TEST_P(EveryProfile, DrawsFollowPdfAndWeightsAreDensityOverPdf) {
  const auto profile = GetParam().make();
  ASSERT_NE(profile, nullptr);
  const auto r = testing::chiSquareTest(profileSampler(*profile));
  EXPECT_TRUE(r.passes(sidakThreshold(0.01, int(profileCases().size())))) << r.toString();
  EXPECT_NEAR(r.integratedPdf, 1, 1e-3) << r.toString();  // the quadrature's reach across the table's cells
  EXPECT_EQ(r.outside, 0);
}

// ∫ density dΩ = 1, and the mean weight over draws is 1 within 4 standard errors (where the
// profile's integral is exact; a tabulated file's is its own quadrature).
TEST_P(EveryProfile, DensityIntegratesToOneAndTheMeanWeightIsOne) {
  const auto profile = GetParam().make();
  ASSERT_NE(profile, nullptr);
  double integral = 0;
  for (double c : testing::cellIntegrals(testing::sphereDomain(), [&](const Vec3d& d) { return profile->density(d); }))
    integral += c;
  EXPECT_NEAR(integral, 1, 1e-4);
  Rng rng(5, 0, 0);
  double sum = 0, sum2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    double w = 0;
    const double u1 = rng.uniform(), u2 = rng.uniform();
    (void)profile->sample(u1, u2, &w);
    sum += w;
    sum2 += w * w;
  }
  const double mean = sum / n, se = std::sqrt(std::max(0.0, sum2 / n - mean * mean) / n);
  const double tolerance = 4 * se + (GetParam().exactNormalisation ? 0 : 1e-4);
  EXPECT_NEAR(mean, 1, tolerance) << "standard error " << se;
}

std::string caseName(const ::testing::TestParamInfo<ProfileCase>& c) { return c.param.name; }
INSTANTIATE_TEST_SUITE_P(Profiles, EveryProfile, ::testing::ValuesIn(profileCases()), caseName);

}  // namespace
}  // namespace lampyris
