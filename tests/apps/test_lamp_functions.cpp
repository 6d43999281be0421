// A lamp's functions from one trace (`functions:`, DESIGN.md section 9) through `lampyris run`:
// two bare Lambertian LEDs (190 and 100 lm, red), a stop function with both at factor 1 and a
// tail with factors 0.05 and 0.02. Each intensity_<function>.csv must agree bin by bin, within
// its stated noise, with the exact far field (Σ f·Φ/π)·cos θ and with a separate run of only
// those fluxes (grid_compare.h: family-wise α = 1e-3 over the lit bins); the stop function at
// factor 1 everywhere is bit for bit intensity.csv; a stopped run resumes to the same files, and
// two MPI ranks write them as one process.
// Each function has its own image. Bad `functions:` keys exit 2 naming file:line. Seeds fixed
// (3 and 11).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <numbers>

#include "cli.h"
#include "grid_compare.h"
#include "lambertian_grid.h"
#include "lampyris/scene/scene.h"
#include "test_dir.h"

namespace lampyris {
namespace {

namespace fs = std::filesystem;

constexpr long kPasses = 6;

std::string led(const std::string& name, double xMm, double fluxLm) {
  return "  - {name: " + name + ", type: led, position: [" + std::to_string(xMm) +
         ", 0, 0], axis: [0, 0, 1], up: [0, 1, 0], emitter_mm: [1, 1], flux_lm: " + std::to_string(fluxLm) +
         ", distribution: lambertian, spectrum: {peak_nm: 625, fwhm_nm: 18}}\n";
}

std::string scene(const std::string& sources, const std::string& rest, int seed = 3) {
  return "version: 1\nsources:\n" + sources +
         "detectors:\n  intensity: {axis: [0, 0, 1], up: [0, 1, 0], h_deg: [-45, 45, 5], v_deg: [-15, 15, 5], "
         "convention: vertical_polar}\n" +
         rest + "trace: {seed: " + std::to_string(seed) +
         ", photons_per_pass: 100000, min_passes: 2, max_passes: " + std::to_string(kPasses) +
         ", target_noise: 1e-9, max_seconds: 1e9}\n";
}

const std::string kFunctions = R"(functions:
  - name: stop
    regulation: {standard: UN-R148, function: stop, category: S1}
    sources: {"led*": 1.0}
  - name: tail
    regulation: {standard: UN-R148, function: rear_position, category: R1}
    sources: {"led1": 0.05, "led2": 0.02}
)";

fs::path run(const fs::path& dir, const std::string& name, const std::string& text, const std::string& extra = "") {
  const std::string file = testing::writeText(dir / (name + ".yaml"), text);
  const auto r = testing::runLampyris("run " + file + extra + " --out " + (dir / name).string(), dir);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  return dir / name;
}

IntensityGrid readGrid(const fs::path& file) {
  auto g = readIntensityCsv(file.string(), AngleConvention::VerticalPolar);
  EXPECT_TRUE(g.ok()) << (g.ok() ? "" : g.error().toString());
  return g.ok() ? *g : IntensityGrid{};
}

TEST(LampFunctions, EachFunctionIsItsFluxesTracedAloneWithinNoise) {
  const auto dir = testing::testDir("lamp_functions_grids");
  const fs::path lamp = run(dir, "lamp", scene(led("led1", 0, 190) + led("led2", 10, 100), kFunctions));
  const fs::path tailAlone = run(dir, "tail_alone", scene(led("led1", 0, 9.5) + led("led2", 10, 2), "", 11));
  const auto loaded = loadScene((dir / "lamp.yaml").string());
  ASSERT_TRUE(loaded.ok()) << loaded.error().toString();

  const IntensityGrid stop = readGrid(lamp / "intensity_stop.csv"), tail = readGrid(lamp / "intensity_tail.csv");
  EXPECT_EQ(testing::slurp(lamp / "intensity_stop.csv"), testing::slurp(lamp / "intensity.csv"))
      << "every factor 1: the function is the lamp as traced";
  const int bins = stop.h.count() * stop.v.count();
  EXPECT_EQ(testing::expectGridsAgreeWithinNoise(stop, testing::lambertianGrid(*loaded, 290), kPasses, "stop", "exact"),
            bins);
  EXPECT_EQ(
      testing::expectGridsAgreeWithinNoise(tail, testing::lambertianGrid(*loaded, 11.5), kPasses, "tail", "exact"),
      bins);
  EXPECT_EQ(testing::expectGridsAgreeWithinNoise(tail, readGrid(tailAlone / "intensity.csv"), kPasses, "tail",
                                                 "tail traced alone"),
            bins);
  // The tail's relative noise is the lamp's (a fixed share of the same photons), not 25 times it.
  const size_t hv = size_t(stop.index(9, 3));
  EXPECT_NEAR(tail.relNoise[hv], stop.relNoise[hv], 0.5 * stop.relNoise[hv]);
  EXPECT_TRUE(fs::exists(lamp / "intensity_tail.ies"));
  const auto info = testing::runLampyris("info " + (dir / "lamp.yaml").string(), dir);
  EXPECT_NE(
      info.out.find("function tail: UN-R148 rear_position R1, 11.5 lm from 2 sources (led1 at 0.05, led2 at 0.02)"),
      std::string::npos)
      << info.out;
}

TEST(LampFunctions, AStoppedRunResumesToTheSameFunctions) {
  const auto dir = testing::testDir("lamp_functions_resume");
  const std::string text = scene(led("led1", 0, 190) + led("led2", 10, 100), kFunctions);
  const fs::path whole = run(dir, "whole", text);
  testing::writeText(dir / "part.yaml", text);
  const std::string partOut = (dir / "part").string();
  // Stopped early by a loose noise target, then --resume to the pass limit.
  auto r =
      testing::runLampyris("run " + (dir / "part.yaml").string() + " --out " + partOut + " --target-noise 0.5", dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_LT(YAML::LoadFile(partOut + "/run.json")["passes"].as<long>(), kPasses) << "stopped by the loose target";
  r = testing::runLampyris("run " + (dir / "part.yaml").string() + " --out " + partOut + " --resume", dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_GT(YAML::LoadFile(partOut + "/run.json")["resumed_from_pass"].as<long>(), 0);
  for (const char* f : {"intensity_stop.csv", "intensity_tail.csv"})
    EXPECT_EQ(testing::slurp(whole / f), testing::slurp(fs::path(partOut) / f)) << f;
}

// Under mpirun the ranks share the photon passes and their per-group tallies: two ranks write
// every function's file bit for bit as one process.
TEST(LampFunctions, TwoRanksWriteTheOneProcessFunctions) {
  if (!testing::builtWithMpi()) GTEST_SKIP() << "built without MPI (CMake found no MPI): mpirun tests not run";
  const auto dir = testing::testDir("lamp_functions_mpi");
  const std::string file =
      testing::writeText(dir / "lamp.yaml", scene(led("led1", 0, 190) + led("led2", 10, 100), kFunctions));
  const std::string args = "run " + file + " --threads 1 --out ";
  ASSERT_EQ(testing::runLampyris(args + (dir / "one").string(), dir).exitCode, 0);
  const auto two = testing::runLampyrisUnderMpi(2, args + (dir / "two").string(), dir);
  ASSERT_EQ(two.exitCode, 0) << two.err;
  for (const char* f : {"intensity_stop.csv", "intensity_tail.csv"})
    EXPECT_EQ(testing::slurp(dir / "one" / f), testing::slurp(dir / "two" / f)) << f;
}

// With an image, each function has its own, its sources at the function's fluxes: an
// orthographic image's intensity Σ L·A on the axis is Σ f·Φ/π (the LEDs seen directly), within
// 4 of its standard errors.
TEST(LampFunctions, EachFunctionHasItsImage) {
  const auto dir = testing::testDir("lamp_functions_images");
  std::string text = scene(led("led1", 0, 190) + led("led2", 10, 100), kFunctions);
  const std::string grid = "convention: vertical_polar}\n";
  text.replace(text.find(grid), grid.size(),
               grid + "  images:\n    - {name: hv, view: {h_deg: 0, v_deg: 0}, pixels: [40, 20], pixel_mm: 0.5}\n");
  const fs::path out = run(dir, "lamp", text);
  const YAML::Node images = YAML::LoadFile((out / "run.json").string())["images"];
  ASSERT_EQ(images.size(), 2u);
  const std::vector<std::pair<std::string, double>> expected{{"stop", 290}, {"tail", 11.5}};
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(images[i]["name"].as<std::string>(), "hv_" + expected[i].first);
    EXPECT_EQ(images[i]["function"].as<std::string>(), expected[i].first);
    const double cd = images[i]["intensity_cd"].as<double>(), sigma = images[i]["intensity_sigma_cd"].as<double>();
    EXPECT_NEAR(cd, expected[i].second / std::numbers::pi, 4 * sigma) << expected[i].first;
    EXPECT_TRUE(fs::exists(out / ("image_hv_" + expected[i].first + ".png")));
  }
  EXPECT_FALSE(fs::exists(out / "image_hv.png")) << "a functions: scene has no image of every source at once";
}

struct BadFunctions {
  std::string what, functions, message;
};

TEST(LampFunctions, BadKeysExit2NamingTheLine) {
  const auto dir = testing::testDir("lamp_functions_errors");
  const std::string two = led("led1", 0, 190) + led("led2", 10, 100);
  const std::string reg = "    regulation: {standard: UN-R148, function: stop, category: S1}\n";
  const std::vector<BadFunctions> cases{
      {"glob", "functions:\n  - name: stop\n" + reg + "    sources: {\"lde*\": 1}\n",
       ":10:15: found a flux factor for sources 'lde*', expected a name or glob matching a source (led1, led2)"},
      {"twice", "functions:\n  - name: stop\n" + reg + "    sources: {\"led*\": 1, led1: 0.5}\n",
       "found source 'led1' named by both 'led*' and 'led1'"},
      {"negative", "functions:\n  - name: stop\n" + reg + "    sources: {led1: -1}\n",
       "found flux factor -1, expected a number ≥ 0"},
      {"name", "functions:\n  - name: stop/tail\n" + reg + "    sources: {led1: 1}\n",
       ":8:11: found function name 'stop/tail', expected letters, digits"},
      {"dup",
       "functions:\n  - name: a\n" + reg + "    sources: {led1: 1}\n  - name: a\n" + reg + "    sources: {led1: 1}\n",
       ":11:5: found function 'a' twice"},
      {"both",
       "regulation: {standard: UN-R148, function: stop, category: S1}\nfunctions:\n  - name: a\n" + reg +
           "    sources: {led1: 1}\n",
       "found both 'regulation' and 'functions'"},
      {"d_lamps", "functions:\n  - name: a\n" + reg + "    sources: {\"led*\": 1}\n    d_lamps: [led1, led2]\n",
       "found 'd_lamps' in function 'a', expected it only with a regulation marked_d: true"},
      {"condition",
       "functions:\n  - name: a\n    regulation: {standard: UN-R148, function: stop, category: S2, "
       "condition: dusk}\n    sources: {led1: 1}\n",
       "found condition 'dusk', expected day or night"},
  };
  for (const auto& c : cases) {
    const std::string file = testing::writeText(dir / (c.what + ".yaml"), scene(two, c.functions));
    const auto r = testing::runLampyris("run " + file + " --out " + (dir / c.what).string(), dir);
    EXPECT_EQ(r.exitCode, 2) << c.what;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.what << ": " << r.err;
    EXPECT_FALSE(fs::exists(dir / c.what / "intensity.csv")) << c.what;
  }
}

}  // namespace
}  // namespace lampyris
