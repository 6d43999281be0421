// Ceres fits: synthetic tables from known parameters with 2% multiplicative noise give the
// parameters back within 2%; the real surface-scatter tables fit better than their best
// Lambertian; the .fit.yaml round-trips into a `fitted` BSDF that passes the shared checks.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "bsdf_checks.h"
#include "lampyris/bsdf/analytic.h"
#include "lampyris/bsdf/fit.h"
#include "lampyris/bsdf/measured.h"
#include "lampyris/core/rng.h"
#include "lampyris/core/text.h"

namespace lampyris {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
const std::string kReal = std::string(LAMPYRIS_TEST_DATA_DIR) + "/real/bsdf/";

// A synthetic goniometric table of f on θi × θs × φs, each value times (1 + 0.02 z), z ~ N(0, 1)
// (Box–Muller on the counter RNG, fixed seed).
template <typename F>
std::vector<MeasuredPoint> synthetic(F f, uint64_t seed) {
  std::vector<MeasuredPoint> pts;
  Rng rng(seed, 0, 0);
  for (double ti : {0.0, 20.0, 40.0, 60.0})
    for (double ts = 0; ts < 88; ts += 2)
      for (double ps = 0; ps <= 180; ps += 7.5) {
        const Vec3d wo{std::sin(ti * kDeg), 0, std::cos(ti * kDeg)};
        const Vec3d wi{std::sin(ts * kDeg) * std::cos(ps * kDeg), std::sin(ts * kDeg) * std::sin(ps * kDeg),
                       std::cos(ts * kDeg)};
        const double z = std::sqrt(-2 * std::log(1 - rng.uniform())) * std::cos(2 * std::numbers::pi * rng.uniform());
        pts.push_back({ti, ts, ps, f(wo, wi) * (1 + 0.02 * z), 0});
      }
  return pts;
}

void expectWithin(const FitResult& fit, const std::string& key, double truth, double relative) {
  EXPECT_NEAR(fit.parameter(key), truth, relative * truth)
      << key << " fitted " << fit.parameter(key) << " truth " << truth;
}

TEST(Fit, RecoversAbgFromNoisyTable) {
  const double A = 0.04, B = 0.003, g = 1.8;
  const auto pts = synthetic([&](const Vec3d& wo, const Vec3d& wi) { return analytic::abg(A, B, g, wo, wi); }, 1);
  const auto fit = fitMeasuredPoints(pts, FitModel::Abg);
  ASSERT_TRUE(fit.ok()) << fit.error().toString();
  std::cout << fitToYaml(*fit);
  expectWithin(*fit, "A", A, 0.02);
  expectWithin(*fit, "B", B, 0.02);
  expectWithin(*fit, "g", g, 0.02);
  EXPECT_NEAR(fit->rmsRel, 0.02, 0.002);  // the residual is the noise put in
}

TEST(Fit, RecoversGgxFromNoisyTable) {
  const double alpha = 0.25, ior = 1.5;
  const auto pts = synthetic(
      [&](const Vec3d& wo, const Vec3d& wi) { return analytic::ggxDielectricReflection(alpha, ior, wo, wi); }, 2);
  const auto fit = fitMeasuredPoints(pts, FitModel::Ggx);
  ASSERT_TRUE(fit.ok()) << fit.error().toString();
  std::cout << fitToYaml(*fit);
  expectWithin(*fit, "alpha", alpha, 0.02);
  expectWithin(*fit, "ior", ior, 0.02);
}

TEST(Fit, RecoversLambertPlusAbgFromNoisyTable) {
  const double rho = 0.3, A = 0.01, B = 0.001, g = 2.2;
  const auto pts = synthetic(
      [&](const Vec3d& wo, const Vec3d& wi) { return analytic::lambert(rho) + analytic::abg(A, B, g, wo, wi); }, 3);
  const auto fit = fitMeasuredPoints(pts, FitModel::LambertAbg);
  ASSERT_TRUE(fit.ok()) << fit.error().toString();
  std::cout << fitToYaml(*fit);
  expectWithin(*fit, "reflectance", rho, 0.02);
  expectWithin(*fit, "A", A, 0.02);
  expectWithin(*fit, "B", B, 0.02);
  expectWithin(*fit, "g", g, 0.02);
}

TEST(Fit, RecoversLambertPlusGgxFromNoisyTable) {
  const double rho = 0.5, alpha = 0.15, ior = 1.6;
  const auto pts = synthetic(
      [&](const Vec3d& wo, const Vec3d& wi) {
        return analytic::lambert(rho) + analytic::ggxDielectricReflection(alpha, ior, wo, wi);
      },
      4);
  const auto fit = fitMeasuredPoints(pts, FitModel::LambertGgx);
  ASSERT_TRUE(fit.ok()) << fit.error().toString();
  expectWithin(*fit, "reflectance", rho, 0.02);
  expectWithin(*fit, "alpha", alpha, 0.02);
  expectWithin(*fit, "ior", ior, 0.02);
}

// rms of ln f about its weighted geometric mean: the residual of the best Lambertian, an
// independent baseline a two-lobe model must beat.
double lambertBaseline(const MeasuredTable& t, double nm) {
  double sum = 0, sum2 = 0;
  int n = 0;
  for (const auto& p : t.points)
    if (p.value > 0 && p.nm == nm && p.thetaSDeg < 90) {
      sum += std::log(p.value);
      sum2 += std::log(p.value) * std::log(p.value);
      ++n;
    }
  const double mean = sum / n;
  return std::sqrt(std::max(0.0, sum2 / n - mean * mean));
}

TEST(Fit, RealSurfaceScatterTablesFit) {
  for (const char* name : {"test_13_planesymmetric_brdf_zemax.bsdf", "test_brdf_viewer_2D_data.csv"}) {
    const auto table = readMeasuredTable(kReal + name);
    ASSERT_TRUE(table.ok()) << table.error().toString();
    for (FitModel m : {FitModel::LambertAbg, FitModel::LambertGgx}) {
      const auto fit = fitMeasuredTable(*table, m);
      ASSERT_TRUE(fit.ok()) << fit.error().toString();
      std::cout << "---- " << name << "\n" << fitToYaml(*fit);
      EXPECT_LT(fit->rmsLog, lambertBaseline(*table, fit->wavelengthNm)) << name << " " << fitModelName(m);
      // A fitted sum that returns more than it receives at some incidence must say so.
      bool excess = false, warned = false;
      for (const auto& inc : fit->incidences) excess = excess || inc.tisFitted > 1.02;
      for (const auto& w : fit->warnings)
        warned = warned || w.find("returns more than it receives") != std::string::npos;
      if (excess) {
        EXPECT_TRUE(warned) << fitToYaml(*fit);
      }
      EXPECT_FALSE(fitPlotSvg(*table, *fit).empty());
    }
  }
}

TEST(Fit, KlemsSystemIsNotFitted) {
  const auto table = readMeasuredTable(kReal + "2011-SA1.XML");
  ASSERT_TRUE(table.ok());
  const auto fit = fitMeasuredTable(*table, FitModel::LambertAbg);
  ASSERT_FALSE(fit.ok());
  EXPECT_NE(fit.error().toString().find("not fitted"), std::string::npos) << fit.error().toString();
}

// The fitted material: yaml round trip, same values, and the shared checks.
TEST(Fit, FittedMaterialRoundTripsAndPassesChecks) {
  const double rho = 0.3, A = 0.01, B = 0.001, g = 2.2;
  const auto pts = synthetic(
      [&](const Vec3d& wo, const Vec3d& wi) { return analytic::lambert(rho) + analytic::abg(A, B, g, wo, wi); }, 5);
  const auto fit = fitMeasuredPoints(pts, FitModel::LambertAbg);
  ASSERT_TRUE(fit.ok());
  const auto dir = std::filesystem::temp_directory_path() / "lampyris_bsdf_tests";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "satin.fit.yaml").string();
  ASSERT_TRUE(writeFileAtomically(path, fitToYaml(*fit)).ok());
  const auto loaded = loadFittedBsdf(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().toString();
  const auto direct = makeFittedBsdf(*fit);
  const Vec3d wo{std::sin(0.5), 0, std::cos(0.5)}, wi = normalize(Vec3d{-0.4, 0.1, 0.8});
  EXPECT_NEAR((*loaded)->eval(wo, wi, 550, TransportMode::Radiance), direct->eval(wo, wi, 550, TransportMode::Radiance),
              1e-6);
  checkBsdf(**loaded);

  std::ofstream(dir / "bad.fit.yaml") << "model: abg\nparameters: {A: 0.1, B: 0.01}\nrms_log: 0.1\n";
  const auto bad = loadFittedBsdf((dir / "bad.fit.yaml").string());
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().toString().find("found no parameter 'g'"), std::string::npos) << bad.error().toString();

  // A misspelt key is reported as itself, at its line, with the key meant: before the missing
  // parameter it leaves (the model's parameters are the valid keys of `parameters`).
  struct Misspelt {
    const char* text;
    int line;
    const char* message;
  };
  const Misspelt cases[] = {
      {"model: abg\nparameters: {A: 0.1, B: 0.01, gg: 2}\nrms_log: 0.1\n", 2, "unknown key 'gg' (did you mean 'g'?)"},
      {"model: abg\nparameters: {A: 0.1, B: 0.01, g: 2}\nrms_lg: 0.1\n", 3,
       "unknown key 'rms_lg' (did you mean 'rms_log'?)"},
      {"modle: abg\nparameters: {A: 0.1, B: 0.01, g: 2}\n", 1, "unknown key 'modle' (did you mean 'model'?)"},
      {"model: abg\nparameters: {A: 0.1, B: 0.01, g: 2}\nincidences:\n  - {theta_i_deg: 0, tis_fited: 0.5}\n", 4,
       "unknown key 'tis_fited' (did you mean 'tis_fitted'?)"},
  };
  for (const auto& c : cases) {
    std::ofstream(dir / "misspelt.fit.yaml") << c.text;
    const auto r = readFitYaml((dir / "misspelt.fit.yaml").string());
    ASSERT_FALSE(r.ok()) << c.text;
    EXPECT_EQ(r.error().message, c.message) << r.error().toString();
    EXPECT_EQ(r.error().line, c.line) << r.error().toString();
  }
}

}  // namespace
}  // namespace lampyris
