// `lampyris tolerance` with tolerances that change light paths (re-traced per sample with common
// random numbers): acceptance 3 of the tolerance issue (an LED's position tolerance in the
// paraboloid cup: the study's extreme on-axis intensities equal independent re-traces of the
// lamp with the LED at those positions), the variance reduction of the common random numbers,
// a mirror's reflectance tolerance against the analytic I = R·Φ/π·cos θ, and bad keys.
// Seeds fixed (tracer 3, 1, 2 and 11; tolerance samples 7); bounds at 4 σ of the tracer's noise.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <sstream>

#include "bad_tolerances.h"
#include "cli.h"
#include "far_field_exact.h"
#include "lampyris/photometry/intensity_grid.h"
#include "lampyris/regulation/checker.h"
#include "lampyris/scene/scene.h"
#include "test_dir.h"

namespace lampyris {

namespace fs = std::filesystem;

namespace {

// The paraboloid cup (focal length 5 mm, aperture radius 20 mm, mirror 0.88) with its 1 mm LED
// at `led` (the focus is the origin), a UN R148 stop lamp grid, a fixed photon budget.
std::string cupScene(const std::string& led, const std::string& tolerances, long photons = 100'000) {
  return "version: 1\ngeometry:\n"
         "  - {name: Reflector, shape: {type: paraboloid, vertex: [0, 0, -5], axis: [0, 0, 1], focal_mm: 5, "
         "aperture_radius: 20}, material: al}\n"
         "materials:\n  al: {type: mirror, reflectance: 0.88}\n  black: {type: absorber}\n"
         "sources:\n  - {name: led, type: led, position: [" +
         led +
         "], axis: [0, 0, 1], up: [0, 1, 0], emitter_mm: [1, 1], flux_lm: 30,\n"
         "     distribution: lambertian, spectrum: {peak_nm: 625, fwhm_nm: 18}}\n"
         "detectors:\n  intensity: {axis: [0, 0, 1], up: [0, 1, 0], h_deg: [-45, 45, 5], v_deg: [-15, 15, 5], "
         "convention: vertical_polar}\n"
         "regulation: {standard: UN-R148, function: stop, category: S1, color: red}\n"
         "trace: {seed: 3, photons_per_pass: " +
         std::to_string(photons) + ", min_passes: 4, max_passes: 4, target_noise: 1e-9, max_seconds: 1e9}\n" +
         tolerances;
}

// tolerance_samples.csv as columns by header name.
std::map<std::string, std::vector<std::string>> readSamples(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  for (std::stringstream ss(line); std::getline(ss, line, ',');) names.push_back(line);
  std::map<std::string, std::vector<std::string>> cols;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    for (const auto& n : names) {
      std::string cell;
      std::getline(ss, cell, ',');
      cols[n].push_back(cell);
    }
  }
  return cols;
}

double at(const std::map<std::string, std::vector<std::string>>& cols, const std::string& name, size_t k) {
  const auto it = cols.find(name);
  if (it == cols.end() || k >= it->second.size()) {
    ADD_FAILURE() << "no column '" << name << "' row " << k << " in tolerance_samples.csv";
    return NAN;
  }
  return std::stod(it->second[k]);
}

struct HvValue {
  double cd = NAN, relNoise = NAN;
};

// The H-V intensity and its rel_noise of `lampyris run` on `scene`.
HvValue runHv(const fs::path& dir, const std::string& scene, const std::string& options) {
  const std::string path = testing::writeText(dir / "scene.yaml", scene);
  const auto r = testing::runLampyris("run " + path + " --out " + (dir / "out").string() + " " + options, dir);
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
  auto grid = readIntensityCsv((dir / "out" / "intensity.csv").string(), AngleConvention::VerticalPolar);
  if (!grid) {
    ADD_FAILURE() << grid.error().toString();
    return {};
  }
  int ih = 0, iv = 0;
  EXPECT_TRUE(regulation::binCentredOn(*grid, {0, 0}, ih, iv));
  return {grid->intensity(ih, iv), grid->relNoise[grid->index(ih, iv)]};
}

std::string xyz(double x, double y, double z) {
  char buf[120];
  std::snprintf(buf, sizeof buf, "%.9g, %.9g, %.9g", x, y, z);
  return buf;
}

}  // namespace

// Acceptance 3: the LED moved within ±0.4 mm of the cup's focus on each axis. The samples with
// the lowest and the highest H-V intensity are traced again as separate lamps, the LED placed
// at their drawn offsets, with other photons (seed 11): each equals the study's value within
// 4 σ of the two traces' noise, and the spread is many times that noise.
TEST(ToleranceRetrace, PositionSpreadInTheCupMatchesRetracesAtTheExtremes) {
  const auto dir = testing::testDir("tolerance_position_cup");
  const std::string tol =
      "tolerances:\n  samples: 10\n  seed: 7\n  sources:\n    led: {position_mm: {uniform: [-0.4, 0.4]}}\n";
  const std::string path = testing::writeText(dir / "scene.yaml", cupScene("0, 0, 0", tol, 50'000));
  const auto r = testing::runLampyris("tolerance " + path + " --out " + (dir / "out").string(), dir);
  ASSERT_NE(r.exitCode, 2) << r.out << r.err;
  const auto cols = readSamples(dir / "out" / "tolerance_samples.csv");
  ASSERT_EQ(cols.at("sample").size(), 10u);
  size_t lo = 0, hi = 0;
  for (size_t k = 0; k < 10; ++k) {
    if (at(cols, "H-V (cd)", k) < at(cols, "H-V (cd)", lo)) lo = k;
    if (at(cols, "H-V (cd)", k) > at(cols, "H-V (cd)", hi)) hi = k;
  }
  double sigma = 0;
  for (const size_t k : {lo, hi}) {
    const std::string led =
        xyz(at(cols, "led dx_mm (mm along the source's x)", k), at(cols, "led dy_mm (mm along the source's y)", k),
            at(cols, "led dz_mm (mm along the source's z)", k));
    const auto sub = dir / ("retrace_" + std::to_string(k));
    fs::create_directories(sub);
    const HvValue direct = runHv(sub, cupScene(led, "", 50'000), "--seed 11");
    const double study = at(cols, "H-V (cd)", k);
    sigma = std::sqrt(2.0) * direct.relNoise * direct.cd;  // two traces of the same photon count
    EXPECT_NEAR(study, direct.cd, 4 * sigma) << "sample " << k << " LED at [" << led << "]";
    std::printf("sample %zu, LED at [%s] mm: H-V %.1f cd in the study, %.1f cd re-traced alone (σ %.1f cd)\n", k,
                led.c_str(), study, direct.cd, sigma);
  }
  const double spread = at(cols, "H-V (cd)", hi) - at(cols, "H-V (cd)", lo);
  EXPECT_GT(spread, 10 * sigma) << "the position tolerance should move H-V far beyond the tracer's noise";
  const YAML::Node t = YAML::LoadFile((dir / "out" / "tolerance.json").string());
  EXPECT_EQ(t["retrace"]["samples"].as<long>(), 10);
  EXPECT_EQ(t["retrace"]["passes_per_sample"].as<long>(), 4);
  // report.html's tolerance section: the yield and histograms with the limits marked.
  const std::string page = testing::slurp(dir / "out" / "report.html");
  EXPECT_NE(page.find("<section id='tolerance'>"), std::string::npos);
  EXPECT_NE(page.find("<figure class='tolerance-histogram'"), std::string::npos);
  EXPECT_NE(page.find("<line class='limit'"), std::string::npos);
}

// Common random numbers: the same study traced with two tracer seeds (1 and 2) draws the same
// LED offsets (σ 0.01 mm). The difference between sample k and sample 0 within one study has
// a noise variance Var(X)/2, X the difference of that difference between the two studies; an
// independent trace's noise variance on one sample is Var(Y)/2, Y = study 2 − study 1 at the
// same k. Their ratio is 1 − ρ, ρ the correlation between samples the photons share: far below 1.
TEST(ToleranceRetrace, CommonRandomNumbersCancelTheNoiseOfSmallDifferences) {
  const auto dir = testing::testDir("tolerance_crn");
  const std::string tol =
      "tolerances:\n  samples: 12\n  seed: 7\n  sources:\n    led: {position_mm: {normal_sigma: 0.01}}\n";
  const std::string path = testing::writeText(dir / "scene.yaml", cupScene("0, 0, 0", tol, 25'000));
  std::map<std::string, std::vector<std::string>> study[2];
  for (int i = 0; i < 2; ++i) {
    const auto out = dir / ("out" + std::to_string(i + 1));
    const auto r =
        testing::runLampyris("tolerance " + path + " --seed " + std::to_string(i + 1) + " --out " + out.string(), dir);
    ASSERT_NE(r.exitCode, 2) << r.out << r.err;
    study[i] = readSamples(out / "tolerance_samples.csv");
  }
  double msX = 0, msY = 0;
  for (size_t k = 1; k < 12; ++k) {
    const double a = at(study[0], "H-V (cd)", k) - at(study[0], "H-V (cd)", 0);
    const double b = at(study[1], "H-V (cd)", k) - at(study[1], "H-V (cd)", 0);
    msX += (a - b) * (a - b) / 11;
    const double y = at(study[1], "H-V (cd)", k) - at(study[0], "H-V (cd)", k);
    msY += y * y / 11;
  }
  ASSERT_GT(msY, 0) << "two tracer seeds gave the same intensities";
  const double ratio = msX / msY;  // (Var(X)/2) / (Var(Y)/2)
  std::printf("variance of a difference of two samples, common over independent photons: %.4f\n", ratio);
  EXPECT_LT(ratio, 0.1) << "common random numbers should cancel most of the noise of a small difference";
}

// A flat mirror 5 mm in front of an LED facing it: every path that reaches the grid meets the
// mirror once, so I(H-V) = R · Φ/π · (bin mean of cos θ). Per sample, I/R is that constant:
// the same within 1e-7 across samples (the same photons, a weight ∝ R; the CSV's 9 digits and
// the tallies' rounding, against a trace noise of 2 %), and equal to the analytic value within
// 4 σ of the bin's binomial noise.
namespace {

// A Lambertian LED of 100 lm over a 400 mm mirror (R = 0.7) whose reflectance the tolerances
// draw in [0.5, 0.9], 4 passes of `photons`; `tolerances` the block's other lines.
std::string mirrorScene(long photons, const std::string& tolerances) {
  return "version: 1\ngeometry:\n  - {name: Mirror, shape: {type: rectangle, center: [0, 0, -5], normal: [0, 0, 1], "
         "up: "
         "[0, 1, 0], size: [400, 400]}, material: mir}\n"
         "materials:\n  mir: {type: mirror, reflectance: 0.7}\n"
         "sources:\n  - {name: led, type: led, position: [0, 0, 0], axis: [0, 0, -1], up: [0, 1, 0], emitter_mm: [1, "
         "1], "
         "flux_lm: 100,\n     distribution: lambertian, spectrum: {peak_nm: 625, fwhm_nm: 18}}\n"
         "detectors:\n  intensity: {axis: [0, 0, 1], up: [0, 1, 0], h_deg: [-45, 45, 5], v_deg: [-15, 15, 5], "
         "convention: vertical_polar}\n"
         "regulation: {standard: UN-R148, function: stop, category: S1, color: red}\n"
         "trace: {seed: 3, photons_per_pass: " +
         std::to_string(photons) +
         ", min_passes: 4, max_passes: 4, target_noise: 1e-9, max_seconds: 1e9}\n"
         "tolerances:\n" +
         tolerances + "  materials:\n    mir: {reflectance: {uniform: [0.5, 0.9]}}\n";
}

}  // namespace

TEST(ToleranceRetrace, MirrorReflectanceToleranceIsProportional) {
  const auto dir = testing::testDir("tolerance_reflectance");
  const std::string scene = mirrorScene(100'000, "  samples: 6\n  seed: 7\n");
  const std::string path = testing::writeText(dir / "scene.yaml", scene);
  const auto r = testing::runLampyris("tolerance " + path + " --out " + (dir / "out").string(), dir);
  ASSERT_NE(r.exitCode, 2) << r.out << r.err;
  const auto cols = readSamples(dir / "out" / "tolerance_samples.csv");
  auto loaded = loadScene(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().toString();
  IntensityGrid g = loaded->intensity->grid;
  int ih = 0, iv = 0;
  ASSERT_TRUE(regulation::binCentredOn(g, {0, 0}, ih, iv));
  const double cosMean =
      testing::binAverage(g, loaded->intensity->frame, ih, iv, [](const Vec3d& d) { return std::max(0.0, d.z); });
  const double perR = 100 / std::numbers::pi * cosMean;  // cd per unit reflectance
  const double binShare = cosMean / std::numbers::pi * std::pow(5 * std::numbers::pi / 180, 2);  // of the photons
  const double relNoise = std::sqrt((1 - binShare) / (4e5 * binShare));
  const double first = at(cols, "H-V (cd)", 0) / at(cols, "mir reflectance (1)", 0);
  double lo = 1, hi = 0;
  for (size_t k = 0; k < 6; ++k) {
    const double R = at(cols, "mir reflectance (1)", k), cd = at(cols, "H-V (cd)", k);
    lo = std::min(lo, R), hi = std::max(hi, R);
    EXPECT_NEAR(cd / R, first, 1e-7 * first) << "sample " << k << ", R " << R;
    EXPECT_NEAR(cd / R, perR, 4 * relNoise * perR) << "sample " << k << ", R " << R;
  }
  EXPECT_GT(hi - lo, 0.2) << "the draws should span much of [0.5, 0.9]";
}

// Under mpirun the ranks share the nominal run's passes and then the samples (5 samples over 2
// ranks: 3 and 2), and rank 0 writes the one process's samples and yield, bit for bit.
TEST(ToleranceRetrace, MpiRanksShareTheSamplesAndGiveTheOneProcessResult) {
  if (!testing::builtWithMpi()) GTEST_SKIP() << "built without MPI";
  const auto dir = testing::testDir("tolerance_mpi");
  const std::string scene =
      mirrorScene(20'000, "  samples: 5\n  seed: 7\n  sources:\n    led: {flux_lm: {normal: [100, 5]}}\n");
  const std::string path = testing::writeText(dir / "scene.yaml", scene);
  const auto one = testing::runLampyris("tolerance " + path + " --threads 1 --out " + (dir / "one").string(), dir);
  ASSERT_NE(one.exitCode, 2) << one.out << one.err;
  const auto two =
      testing::runLampyrisUnderMpi(2, "tolerance " + path + " --threads 1 --out " + (dir / "two").string(), dir);
  ASSERT_EQ(two.exitCode, one.exitCode) << two.out << two.err;
  EXPECT_EQ(testing::slurp(dir / "two" / "tolerance_samples.csv"),
            testing::slurp(dir / "one" / "tolerance_samples.csv"));
  const YAML::Node a = YAML::LoadFile((dir / "one" / "tolerance.json").string());
  const YAML::Node b = YAML::LoadFile((dir / "two" / "tolerance.json").string());
  for (const char* key : {"yield", "points", "first_to_fail"}) {
    YAML::Emitter ea, eb;
    ea << a[key];
    eb << b[key];
    EXPECT_EQ(std::string(eb.c_str()), std::string(ea.c_str())) << key;
  }
}

// The re-traced keys' bad values: exit 2, the scene's file:line, what was found, no output.
TEST(ToleranceRetrace, BadKeysExitTwoWithFileLine) {
  const std::vector<testing::BadTolerance> cases = {
      {"tolerances:\n  parts:\n    Lens*: {translate_mm: {normal_sigma: 0.1}}\n",
       ":16:", "found tolerances for parts 'Lens*', expected a name or glob matching a part (Reflector)"},
      {"tolerances:\n  parts:\n    Reflector: {}\n", ":16:", "expected translate_mm or rotate_deg"},
      {"tolerances:\n  parts:\n    Reflector: {rotate_deg: {normal_sigma: 0.1, uniform: [0, 1]}}\n",
       ":16:", "found both of normal_sigma and uniform in 'rotate_deg'"},
      {"tolerances:\n  materials:\n    al: {reflectance: {uniform: [0.9, 1.2]}}\n", ":16:", "0 ≤ lo < hi ≤ 1"},
      {"tolerances:\n  materials:\n    al: {reflectance: {normal: [0.9, 0.05]}}\n", ":16:", "mean + 3·sigma ≤ 1"},
      {"tolerances:\n  materials:\n    al: {transmittance: {uniform: [0.1, 0.2]}}\n", ":16:", "a lambert diffuser"},
      {"tolerances:\n  materials:\n    black: {reflectance: {uniform: [0.1, 0.2]}}\n",
       ":16:", "material 'black' of type absorber"},
      {"tolerances:\n  materials:\n    steel: {reflectance: {uniform: [0.1, 0.2]}}\n", ":16:", "material 'steel'"},
      {"tolerances:\n  sources:\n    led: {tilt_deg: {normal_sigma: -1}}\n", ":16:", "found normal_sigma -1"},
      {"tolerances:\n  sources:\n    led: {position_mm: {sigma: 0.1}}\n", ":16:", "normal_sigma"},
      {"tolerances:\n  sources:\n    led: {position_mm: {normal_sigma: 0.1, axes: [x, w]}}\n",
       ":16:", "found axis 'w', expected a list of distinct axes out of [x, y, z]"},
      {"tolerances:\n  sources:\n    led: {tilt_deg: {normal_sigma: 0.1, axes: [z]}}\n",
       ":16:", "found axis 'z', expected a list of distinct axes out of [x, y]"},
  };
  testing::expectRefused(cases, [](const std::string& t) { return cupScene("0, 0, 0", t, 1000); });
}

}  // namespace lampyris
