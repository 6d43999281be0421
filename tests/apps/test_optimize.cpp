// `lampyris optimize` (DESIGN.md §8) on a bare Lambertian LED against UN R148 S1, where both goals
// have an analytic answer: the least flux that passes is 60π lm (60 cd at H-V, I = Φ/π there)
// plus the confidence margin of the noise, and the widest margin lies where the H-V minimum's
// margin (I/60 − 1) meets the maximum's (1 − I/260), at I = 2/(1/60 + 1/260) = 97.5 cd. The least
// flux is the pass boundary (a second method: `evaluate` passes at it and not 2 % below it); a
// resumed run replays what it had and ends where the whole run ends; bad keys exit 2 with a line.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "cli.h"
#include "test_dir.h"

namespace lampyris {

namespace {

using namespace lampyris::testing;
namespace fs = std::filesystem;

constexpr double kPi = std::numbers::pi;

std::string ledScene(const std::string& goal, const std::string& varyKey = "sources.led1.flux_lm",
                     int evaluations = 30) {
  return "version: 1\nsources:\n  - {name: led1, type: led, position: [0, 0, 0], axis: [0, 0, 1], up: [0, 1, 0], "
         "emitter_mm: [1, 1], flux_lm: 100,\n     distribution: lambertian, spectrum: {peak_nm: 625, fwhm_nm: 18}}\n"
         "detectors:\n  intensity: {axis: [0, 0, 1], up: [0, 1, 0], h_deg: [-80, 80, 5], v_deg: [-15, 15, 5], "
         "convention: vertical_polar}\n"
         "regulation: {standard: UN-R148, function: stop, category: S1, color: red}\n"
         "trace: {seed: 3, photons_per_pass: 200000, target_noise: 0.01, max_seconds: 30}\n"
         "optimize:\n  vary:\n    - {key: " +
         varyKey + ", range: [20, 1000]}\n  goal: " + goal + "\n  evaluations: " + std::to_string(evaluations) +
         "\n  per_evaluation: {target_noise: 0.02, max_seconds: 10}\n";
}

// The H-V bin's mean of cos θ (5° × 5°, vertical_polar): I there is Φ/π times it.
double hvBinCosine() {
  const double h = 2.5 * kPi / 180, v = 2.5 * kPi / 180;
  // ∫∫ cos H cos V · cos V dH dV / ∫∫ cos V dH dV over |H|, |V| ≤ 2.5°.
  const double cosH = std::sin(h) / h;
  const double cos2V = (v + std::sin(2 * v) / 2) / 2, cosV = std::sin(v);
  return cosH * cos2V / cosV;
}

YAML::Node runOptimize(const fs::path& dir, const std::string& yaml, const std::string& extra = "") {
  writeText(dir / "scene.yaml", yaml);
  const CliResult r =
      runLampyris("optimize " + (dir / "scene.yaml").string() + " --out " + (dir / "out").string() + extra, dir);
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
  return YAML::LoadFile((dir / "out" / "optimize.json").string());
}

}  // namespace

TEST(Optimize, LeastFluxOfABareLambertianLedIsSixtyPiPlusItsNoiseMargin) {
  const auto dir = testDir("optimize-least-flux");
  const YAML::Node o = runOptimize(dir, ledScene("least_flux"));
  const double analytic = 60 * kPi / hvBinCosine();
  const double best = o["best"]["total_flux_lm"].as<double>();
  EXPECT_GE(best, analytic) << "below what an exact far field needs";
  EXPECT_LE(best, 1.03 * analytic);
  EXPECT_LE(o["evaluations"].size(), 30u);
  EXPECT_EQ(o["best"]["verdict"].as<std::string>(), "pass");
  for (const char* f : {"best.yaml", "report.html", "best/report.json", "best/intensity.csv", "best/run.json"})
    EXPECT_TRUE(fs::exists(dir / "out" / f)) << f;
  // The pass boundary, by `evaluate` on the same seed: best.yaml passes, 2 % less flux does not.
  const CliResult at =
      runLampyris("evaluate " + (dir / "out" / "best.yaml").string() + " --out " + (dir / "at").string(), dir);
  EXPECT_EQ(at.exitCode, 0) << at.out;
  YAML::Node below = YAML::LoadFile((dir / "out" / "best.yaml").string());
  below["sources"][0]["flux_lm"] = 0.98 * best;
  YAML::Emitter e;
  e << below;
  writeText(dir / "below.yaml", e.c_str());
  const CliResult under =
      runLampyris("evaluate " + (dir / "below.yaml").string() + " --out " + (dir / "under").string(), dir);
  EXPECT_EQ(under.exitCode, 1) << under.out;
}

// The least flux "passes with confidence": the lamp at it truly meets 60 cd at H-V (found ≥ the
// analytic flux) for at least the one-sided 97.5 % of seeds the checker's two-sided 95 % intervals
// promise, at the fewest passes a run can stop at (2: one degree of freedom, the widest Student
// factor). Over 100 seeds 2.5 misses are expected; more than 8 has probability below 1e-3 when the
// coverage holds, so the test fails only when it does not.
TEST(Optimize, TheLeastFluxCoversTheTrueLeastFluxAtTwoPasses) {
  const auto dir = testDir("optimize-least-flux-coverage");
  std::string yaml = ledScene("least_flux", "sources.led1.flux_lm", 1);
  yaml.replace(yaml.find("trace: {seed: 3, photons_per_pass: 200000, target_noise: 0.01, max_seconds: 30}"), 79,
               "trace: {photons_per_pass: 20000, min_passes: 2, max_passes: 2, max_seconds: 30}");
  writeText(dir / "scene.yaml", yaml);
  const double analytic = 60 * kPi / hvBinCosine();
  int misses = 0, seeds = 100;
  for (int seed = 1; seed <= seeds; ++seed) {
    const auto out = dir / ("out" + std::to_string(seed));
    const CliResult r = runLampyris(
        "optimize " + (dir / "scene.yaml").string() + " --seed " + std::to_string(seed) + " --out " + out.string(),
        dir);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const YAML::Node o = YAML::LoadFile((out / "optimize.json").string());
    ASSERT_EQ(o["best"]["passes"].as<long>(), 2);
    misses += o["best"]["total_flux_lm"].as<double>() < analytic;
  }
  EXPECT_LE(misses, 8) << "of " << seeds << " seeds";
}

TEST(Optimize, MostMarginOfABareLambertianLedBalancesTheMinimumAndTheMaximum) {
  const auto dir = testDir("optimize-most-margin");
  const YAML::Node o = runOptimize(dir, ledScene("most_margin"));
  const double iBest = 2 / (1.0 / 60 + 1.0 / 260);  // cd at H-V
  const double analytic = iBest * kPi / hvBinCosine();
  const double found = o["best"]["parameters"]["sources.led1.flux_lm"].as<double>();
  // The margin's kink is located to the per-evaluation noise: 2 % rms at the brightest bins, so
  // ±4 % holds the crossing at about 2σ of either margin.
  EXPECT_NEAR(found / analytic, 1, 0.04) << found << " lm against " << analytic;
  const double margin = -o["best"]["objective"].as<double>(), sigma = o["best"]["objective_sigma"].as<double>();
  EXPECT_NEAR(margin, iBest / 60 - 1, 3 * sigma + 0.01) << "±" << sigma;
  EXPECT_LE(o["evaluations"].size(), 30u);
}

TEST(Optimize, AResumedRunReplaysItsEvaluationsAndEndsWhereTheWholeRunEnds) {
  const auto dir = testDir("optimize-resume");
  const std::string scene = ledScene("most_margin", "sources.led1.flux_lm", 10);
  const YAML::Node whole = runOptimize(dir, scene);
  YAML::Node partial = YAML::Clone(whole);
  YAML::Node kept;
  for (size_t i = 0; i < 5; ++i) kept.push_back(whole["evaluations"][i]);
  partial["evaluations"] = kept;
  partial.remove("best");
  YAML::Emitter e;
  e << YAML::DoubleQuoted << partial;
  writeText(dir / "out" / "optimize.json", e.c_str());
  const YAML::Node resumed = runOptimize(dir, scene, " --resume");
  ASSERT_EQ(resumed["evaluations"].size(), whole["evaluations"].size());
  for (size_t i = 0; i < 5; ++i)  // replayed: the recorded time, not a new trace's
    EXPECT_EQ(resumed["evaluations"][i]["seconds"].as<double>(), whole["evaluations"][i]["seconds"].as<double>());
  EXPECT_NEAR(resumed["best"]["objective"].as<double>(), whole["best"]["objective"].as<double>(), 1e-9);
}

// most_uniform on a receiver of two cells, each lit by one LED below its centre: by symmetry the
// cells are equal, U = min/max = 1, when the second LED has the first's 10 lm.
TEST(Optimize, MostUniformMakesTwoSymmetricCellsEqual) {
  const auto dir = testDir("optimize-most-uniform");
  const std::string led = "distribution: lambertian, spectrum: {peak_nm: 555, fwhm_nm: 10}}\n";
  const YAML::Node o = runOptimize(
      dir, "version: 1\nsources:\n  - {name: a, position: [-5, 0, 0], axis: [0, 0, 1], flux_lm: 10, " + led +
               "  - {name: b, position: [5, 0, 0], axis: [0, 0, 1], flux_lm: 3, " + led +
               "detectors:\n  illuminance:\n    - {name: pair, rectangle: {center: [0, 0, 4], normal: [0, 0, -1], "
               "up: [0, 1, 0], size: [10, 5]}, pixels: [2, 1], method: photons}\n"
               "trace: {seed: 5, photons_per_pass: 100000, target_noise: 0.005, max_seconds: 30}\n"
               "optimize:\n  vary:\n    - {key: sources.b.flux_lm, range: [1, 30]}\n  goal: most_uniform\n"
               "  receiver: pair\n  evaluations: 16\n  per_evaluation: {target_noise: 0.01, max_seconds: 10}\n");
  const double flux = o["best"]["parameters"]["sources.b.flux_lm"].as<double>();
  const double u = o["best"]["uniformity"].as<double>(), sigma = o["best"]["uniformity_sigma"].as<double>();
  // Each cell's noise is 1 % per evaluation: the equal point is found to about 2 % of the flux.
  EXPECT_NEAR(flux, 10, 0.4) << "uniformity " << u << " ± " << sigma;
  EXPECT_GT(u, 1 - 0.04 - 3 * sigma);
  EXPECT_LE(u, 1.0);
}

TEST(Optimize, BadKeysExitTwoWithTheirLine) {
  const auto dir = testDir("optimize-bad");
  writeText(dir / "scene.yaml", ledScene("least_flux", "sources.led9.flux_lm"));
  CliResult r = runLampyris("optimize " + (dir / "scene.yaml").string() + " --out " + (dir / "o").string(), dir);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("scene.yaml:11"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("found no 'sources.led9.flux_lm'"), std::string::npos) << r.err;
  writeText(dir / "goal.yaml", ledScene("brightest"));
  r = runLampyris("optimize " + (dir / "goal.yaml").string() + " --out " + (dir / "o").string(), dir);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("expected least_flux, most_margin or most_uniform"), std::string::npos) << r.err;
}

}  // namespace lampyris
