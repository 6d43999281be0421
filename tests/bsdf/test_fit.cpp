// Ceres fits, held to answers they did not produce:
// - tables that the independent script tests/data/closed_form_bsdf/make_tables.py wrote from
//   closed forms (NumPy, not the project's code) give the script's parameters back within
//   kSigmas of the fit's own standard errors: their one noise is the tables' rounding to six
//   digits, so a reader's angle or azimuth slip, or a model formula that differs from the
//   published one, shows as a miss of many σ;
// - over 30 copies of a table with independent noise of the fit's noise model (fixed seed), the
//   spread of the fitted parameters matches the reported σ (χ² with 29 dof) and their mean the
//   script's parameters (30 fits: about 4 s in Release);
// - a fit cut short reports NO_CONVERGENCE; the real surface-scatter tables' fits converge and
//   fit better than their best Lambertian; the .fit.yaml round-trips into a `fitted` BSDF that passes the shared
//   checks, and a file written before standard errors and termination were recorded still reads.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "bsdf_checks.h"
#include "lampyris/bsdf/fit.h"
#include "lampyris/bsdf/measured.h"
#include "lampyris/core/rng.h"
#include "lampyris/core/statistics.h"
#include "lampyris/core/text.h"

namespace lampyris {
namespace {

const std::string kReal = std::string(LAMPYRIS_TEST_DATA_DIR) + "/real/bsdf/";
const std::string kClosedForm = std::string(LAMPYRIS_TEST_DATA_DIR) + "/closed_form_bsdf/";

// The estimate's error over σ is normal (≥ 900 independent rounding errors): 5σ two-sided is a
// 6e-7 chance per parameter. The rounding error is not of equal variance in every residual
// (it scales as 1/mantissa), which the covariance assumes: the bound allows for that, not for
// any error of the model.
constexpr double kSigmas = 5;

struct ScriptTable {
  const char* file;
  FitModel model;
  std::vector<std::pair<std::string, double>> truth;  // make_tables.py's parameters
};

const ScriptTable kScriptTables[] = {
    {"lambert_abg.csv", FitModel::LambertAbg, {{"reflectance", 0.3}, {"A", 0.05}, {"B", 0.15}, {"g", 2}}},
    {"lambert_abg.bsdf", FitModel::LambertAbg, {{"reflectance", 0.3}, {"A", 0.05}, {"B", 0.15}, {"g", 2}}},
    {"abg.csv", FitModel::Abg, {{"A", 0.02}, {"B", 0.004}, {"g", 1.7}}},
    {"ggx.csv", FitModel::Ggx, {{"alpha", 0.25}, {"ior", 1.5}}},
    {"lambert_ggx.csv", FitModel::LambertGgx, {{"reflectance", 0.5}, {"alpha", 0.15}, {"ior", 1.6}}},
};

// One test per table (they take 0.5 to 3 s each in Release).
class FitOfScriptTable : public ::testing::TestWithParam<ScriptTable> {};

TEST_P(FitOfScriptTable, GivesBackTheScriptsParameters) {
  const ScriptTable& t = GetParam();
  const auto table = readMeasuredTable(kClosedForm + t.file);
  ASSERT_TRUE(table.ok()) << table.error().toString();
  const auto fit = fitMeasuredTable(*table, t.model);
  ASSERT_TRUE(fit.ok()) << fit.error().toString();
  EXPECT_EQ(fit->termination, "CONVERGENCE") << t.file << ": " << fit->terminationMessage;
  for (const auto& [key, truth] : t.truth) {
    const double sigma = fit->standardError(key), got = fit->parameter(key);
    ASSERT_TRUE(std::isfinite(sigma) && sigma > 0) << t.file << " " << key << "\n" << fitToYaml(*fit);
    std::printf("%s %s: fitted %.9g, truth %g, sigma %.3g, (fitted - truth)/sigma %.2f\n", t.file, key.c_str(), got,
                truth, sigma, (got - truth) / sigma);
    EXPECT_LE(std::abs(got - truth), kSigmas * sigma)
        << t.file << " " << key << ": fitted " << got << " ± " << sigma << ", truth " << truth;
  }
}

INSTANTIATE_TEST_SUITE_P(Fit, FitOfScriptTable, ::testing::ValuesIn(kScriptTables),
                         [](const ::testing::TestParamInfo<ScriptTable>& info) {
                           std::string name = info.param.file;
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

// The table's points with independent noise of the fit's noise model: ln f scattered by
// s/√cos θs (fit.h, "Uncertainty"), Box–Muller on the counter RNG.
std::vector<MeasuredPoint> noisyCopy(const std::vector<MeasuredPoint>& points, double s, uint64_t seed) {
  std::vector<MeasuredPoint> out;
  Rng rng(seed, 0, 0);
  for (auto p : points) {
    const double z = std::sqrt(-2 * std::log(1 - rng.uniform())) * std::cos(2 * std::numbers::pi * rng.uniform());
    p.value *= std::exp(s * z / std::sqrt(std::cos(p.thetaSDeg * std::numbers::pi / 180)));
    out.push_back(p);
  }
  return out;
}

// 30 noisy copies of abg.csv (s = 0.05, seeds 1…30). Per parameter, with σ² the mean reported
// variance: Q = Σ (p_k − p̄)² / σ² follows χ² with 29 dof when σ is right, and p̄ − truth is
// normal with σ/√30. Two-sided, family-wise α = 1e-3 over the 3 parameters × 2 statistics.
TEST(Fit, StandardErrorsMatchTheSpreadOverNoisyTables) {
  const auto table = readMeasuredTable(kClosedForm + "abg.csv");
  ASSERT_TRUE(table.ok()) << table.error().toString();
  const auto& truth = kScriptTables[2].truth;  // abg.csv
  ASSERT_STREQ(kScriptTables[2].file, "abg.csv");
  constexpr int kSets = 30;
  const double alpha = 1e-3 / 6, zBound = normalQuantile(1 - alpha / 2);
  std::vector<std::vector<double>> fitted(truth.size()), variances(truth.size());
  for (int k = 0; k < kSets; ++k) {
    const auto fit = fitMeasuredPoints(noisyCopy(table->points, 0.05, uint64_t(k + 1)), FitModel::Abg);
    ASSERT_TRUE(fit.ok()) << fit.error().toString();
    for (size_t i = 0; i < truth.size(); ++i) {
      fitted[i].push_back(fit->parameter(truth[i].first));
      variances[i].push_back(std::pow(fit->standardError(truth[i].first), 2));
    }
  }
  for (size_t i = 0; i < truth.size(); ++i) {
    double mean = 0, sigma2 = 0;
    for (int k = 0; k < kSets; ++k) {
      mean += fitted[i][size_t(k)] / kSets;
      sigma2 += variances[i][size_t(k)] / kSets;
    }
    const double q = (kSets - 1) * sampleVariance(fitted[i]) / sigma2, tail = chiSquareTail(q, kSets - 1);
    const double z = (mean - truth[i].second) / std::sqrt(sigma2 / kSets);
    std::printf("%s: spread/sigma %.3f (Q %.1f, P(χ²29 > Q) %.3f), mean %.6g vs truth %g (z %.2f)\n",
                truth[i].first.c_str(), std::sqrt(sampleVariance(fitted[i]) / sigma2), q, tail, mean, truth[i].second,
                z);
    EXPECT_TRUE(tail > alpha / 2 && tail < 1 - alpha / 2)
        << truth[i].first << ": spread over sets / reported σ = " << std::sqrt(sampleVariance(fitted[i]) / sigma2)
        << ", P(χ²29 > " << q << ") = " << tail;
    EXPECT_LE(std::abs(z), zBound) << truth[i].first << ": mean " << mean << ", truth " << truth[i].second;
  }
}

TEST(Fit, TooFewIterationsReportNoConvergence) {
  const auto table = readMeasuredTable(kClosedForm + "lambert_abg.csv");
  ASSERT_TRUE(table.ok()) << table.error().toString();
  FitOptions options;
  options.maxIterations = 1;
  const auto fit = fitMeasuredTable(*table, FitModel::LambertAbg, options);
  ASSERT_TRUE(fit.ok()) << fit.error().toString();
  EXPECT_EQ(fit->termination, "NO_CONVERGENCE") << fit->terminationMessage;
  EXPECT_FALSE(fit->converged());
  bool warned = false;
  for (const auto& w : fit->warnings)
    warned = warned || w.find("did not converge: Ceres ended with NO_CONVERGENCE") != std::string::npos;
  EXPECT_TRUE(warned) << fitToYaml(*fit);
  options.maxIterations = 0;
  const auto invalid = fitMeasuredTable(*table, FitModel::LambertAbg, options);
  ASSERT_FALSE(invalid.ok());
  EXPECT_NE(invalid.error().message.find("found max_iterations 0, expected a whole number ≥ 1"), std::string::npos)
      << invalid.error().toString();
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
      EXPECT_EQ(fit->termination, "CONVERGENCE") << name << " " << fitModelName(m) << ": " << fit->terminationMessage;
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

// The fitted material: yaml round trip (standard errors and termination too), same values, and
// the shared checks.
TEST(Fit, FittedMaterialRoundTripsAndPassesChecks) {
  const auto table = readMeasuredTable(kClosedForm + "lambert_abg.csv");
  ASSERT_TRUE(table.ok()) << table.error().toString();
  const auto fit = fitMeasuredTable(*table, FitModel::LambertAbg);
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
  const auto reread = readFitYaml(path);
  ASSERT_TRUE(reread.ok()) << reread.error().toString();
  EXPECT_EQ(reread->termination, fit->termination);
  EXPECT_EQ(reread->terminationMessage, fit->terminationMessage);
  ASSERT_EQ(reread->standardErrors.size(), 4u);
  for (const auto& [key, sigma] : fit->standardErrors)
    EXPECT_NEAR(reread->standardError(key), sigma, 1e-7 * sigma) << key;
  checkBsdf(**loaded);

  // A .fit.yaml written before standard errors and termination were recorded still reads (the
  // contract is extended, never broken): they are unknown, and the fit counts as converged.
  std::ofstream(dir / "old.fit.yaml") << "model: abg\nsource: old.bsdf\nparameters: {A: 0.1, B: 0.01, g: 2}\n"
                                         "rms_log: 0.1\nrms_rel: 0.1\npoints: 40\nstarts: 9\n"
                                         "incidences:\n  - {theta_i_deg: 10, tis_measured: 0.5, tis_fitted: 0.49}\n";
  const auto old = readFitYaml((dir / "old.fit.yaml").string());
  ASSERT_TRUE(old.ok()) << old.error().toString();
  EXPECT_TRUE(old->termination.empty());
  EXPECT_TRUE(old->standardErrors.empty());
  EXPECT_TRUE(old->converged());
  EXPECT_TRUE(loadFittedBsdf((dir / "old.fit.yaml").string()).ok());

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
      {"model: abg\nparameters: {A: 0.1, B: 0.01, g: 2}\nstandard_erors: {A: 0.01}\n", 3,
       "unknown key 'standard_erors' (did you mean 'standard_errors'?)"},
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
