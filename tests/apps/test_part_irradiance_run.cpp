// Part irradiance and the sun sweep through the command line: part_irradiance.csv with its header
// and the figures in run.json; a run resumed from its checkpoint and one under mpirun ending
// bit-identical to one uninterrupted process, and the same photons feeding an illuminance
// receiver beside the parts; sun-sweep's tables over elevations × azimuths (an absorbing plate
// facing up absorbs Eₙ sin(elevation) A / K whatever the azimuth); and every new key's bad input
// refused with exit 2 and one line naming the file and line, with no output.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "bad_input.h"
#include "cli.h"
#include "lampyris/core/statistics.h"
#include "test_dir.h"

namespace lampyris {

namespace {

namespace fs = std::filesystem;

const std::string kScene = R"(version: 1
materials:
  black: {type: absorber}
  grey: {type: lambert, reflectance: 0.5}
geometry:
  - {name: Housing_Left, shape: {type: rectangle, center: [-60, 0, 0], normal: [0, 0, 1], up: [0, 1, 0], size: [100, 100]}, material: black}
  - {name: Housing_Right, shape: {type: rectangle, center: [300, 0, 0], normal: [0, 0, 1], up: [0, 1, 0], size: [100, 100]}, material: grey}
  - {name: Bezel, shape: {type: box, min: [-70, -10, 20], max: [-50, 10, 25]}, material: black}
sources:
  - {name: sun, type: sun, direction: [0, 0, -1], illuminance_lx: 100000}
detectors:
  part_irradiance:
    parts: ["Housing*", "Bezel"]
    patch_mm: 5
trace: {photons_per_pass: 20000, min_passes: 2, max_passes: 6, seed: 5}
)";

// The sun's 5778 K blackbody: lm/W over all wavelengths, Planck's law integrated against the CIE
// ȳ table outside Lampyris (numpy trapezoids, 50 nm – 1 mm); tests/trace checks the tracer's.
constexpr double kSunLmPerW = 92.08;

// The scene with exactly 16 passes (the noise's Student t then has 15 dof) of `photons`.
std::string sixteenPasses(const std::string& scene, long photons) {
  return testing::replaceOnce(scene, "photons_per_pass: 20000, min_passes: 2, max_passes: 6",
                              "photons_per_pass: " + std::to_string(photons) + ", min_passes: 16, max_passes: 16");
}

}  // namespace

TEST(PartIrradianceRun, WritesTheTableAndItsFigures) {
  const auto dir = testing::testDir("part_irradiance_run");
  const std::string scene = testing::writeText(dir / "scene.yaml", sixteenPasses(kScene, 100000));
  const auto r = testing::runLampyris("run " + scene + " --out " + (dir / "out").string(), dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("Bezel: absorbed"), std::string::npos) << r.out;
  const std::string csv = testing::slurp(dir / "out" / "part_irradiance.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "part,absorbed_w,peak_w_m2,peak_x_mm,peak_y_mm,peak_z_mm,rel_noise,ci95_low_w,ci95_high_w");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 3);
  const YAML::Node run = YAML::LoadFile((dir / "out" / "run.json").string());
  const YAML::Node pi = run["part_irradiance"];
  ASSERT_TRUE(pi.IsMap());
  EXPECT_EQ(pi["patch_mm"].as<double>(), 5);
  // The app's efficacy against the independent integral, to the integral's 1e-3 (tests/trace
  // checks the tracer's the same way); the watts below use the app's, so that they test the
  // tracing alone.
  const double wPerLm = pi["watts_per_lumen"]["sun"].as<double>();
  EXPECT_NEAR(1 / wPerLm, kSunLmPerW, 1e-3 * kSunLmPerW);
  ASSERT_EQ(pi["parts"].size(), 3u);
  // The black housing absorbs all but the bezel's shadow (20 × 20 mm); the grey one, far off,
  // half; the bezel's top all. Each within t·σ, σ from the spread of the run's 16 passes (Student
  // t, 15 dof, family-wise false alarm 1e-3 over the three parts), plus 1e-3·w for what the grey
  // housing reflects onto the bezel's side: L = ρEₙ/π seen from the side facing it, 300–400 mm
  // away and 20–25 mm above its plane, gives that side ≈ L·A·z/r³ ≈ 8e-4 Eₙ over its 100 mm²,
  // 2e-4 of the bezel's top; the housings' figures have nothing of the kind (the grey one is
  // coplanar with the black one, and the bezel is black).
  const long passes = pi["passes"].as<long>();
  ASSERT_EQ(passes, 16);
  const double t = familyThreshold(3, double(passes - 1));
  const double en = 100000 * wPerLm;  // W/m²
  auto expectPart = [&](const YAML::Node& p, const std::string& name, double w) {
    EXPECT_EQ(p["name"].as<std::string>(), name);
    EXPECT_NEAR(p["absorbed_w"].as<double>(), w, t * p["absorbed_sigma_w"].as<double>() + 1e-3 * w) << name;
  };
  expectPart(pi["parts"][0], "Housing_Left", en * (0.01 - 0.0004));
  expectPart(pi["parts"][1], "Housing_Right", 0.5 * en * 0.01);
  expectPart(pi["parts"][2], "Bezel", en * 0.0004);
  // 1.6·10⁶ photons: the housings' σ 0.3–0.5 %, the bezel's (1 % of the photons) about 2 %.
  for (int i : {0, 1})
    EXPECT_LT(pi["parts"][i]["absorbed_sigma_w"].as<double>(), 0.006 * pi["parts"][i]["absorbed_w"].as<double>())
        << "too noisy to tell a few per cent";
  EXPECT_EQ(run["illuminance_stage"]["passes"].as<long>(), pi["passes"].as<long>());
  EXPECT_TRUE(fs::exists(dir / "out" / "checkpoint_part_irradiance.lampyris"));
}

// Stopped early by a loose noise target, then resumed to the pass limit: the same table as one
// run straight to the limit, bit for bit; the same again from two MPI ranks; and with an
// illuminance receiver added inside the scene's bounds (so the sun's photon disk stays the
// same), the parts' figures unchanged: one photon pass feeds both, the receiver blocks nothing.
TEST(PartIrradianceRun, ResumesAndRunsUnderMpiBitIdentical) {
  const auto dir = testing::testDir("part_irradiance_resume");
  const std::string scene = testing::writeText(dir / "scene.yaml", kScene);
  const auto whole = testing::runLampyris("run " + scene + " --target-noise 0 --out " + (dir / "whole").string(), dir);
  ASSERT_EQ(whole.exitCode, 0) << whole.err;
  const std::string expected = testing::slurp(dir / "whole" / "part_irradiance.csv");
  const auto cut = dir / "cut";
  ASSERT_EQ(testing::runLampyris("run " + scene + " --target-noise 0.9 --out " + cut.string(), dir).exitCode, 0);
  const long firstPasses = YAML::LoadFile((cut / "run.json").string())["illuminance_stage"]["passes"].as<long>();
  EXPECT_LT(firstPasses, 6);
  const auto resumed = testing::runLampyris("run " + scene + " --target-noise 0 --resume --out " + cut.string(), dir);
  ASSERT_EQ(resumed.exitCode, 0) << resumed.err;
  EXPECT_EQ(YAML::LoadFile((cut / "run.json").string())["illuminance_stage"]["resumed_from_pass"].as<long>(),
            firstPasses);
  EXPECT_EQ(testing::slurp(cut / "part_irradiance.csv"), expected);
  const std::string withReceiver = testing::writeText(
      dir / "receiver.yaml",
      testing::replaceOnce(
          kScene, "detectors:\n",
          "detectors:\n  illuminance:\n    - {name: r, rectangle: {center: [0, 0, 10], normal: [0, 0, 1], up: [0, "
          "1, 0], size: [40, 40]}, pixels: [2, 2]}\n"));
  const auto both =
      testing::runLampyris("run " + withReceiver + " --target-noise 0 --out " + (dir / "both").string(), dir);
  ASSERT_EQ(both.exitCode, 0) << both.err;
  EXPECT_EQ(testing::slurp(dir / "both" / "part_irradiance.csv"), expected);
  EXPECT_TRUE(fs::exists(dir / "both" / "illuminance_r.csv"));
  if (!testing::builtWithMpi()) GTEST_SKIP() << "built without MPI: the mpirun half not run";
  const auto mpi = testing::runLampyrisUnderMpi(
      2, "run " + scene + " --target-noise 0 --threads 1 --out " + (dir / "mpi").string(), dir);
  ASSERT_EQ(mpi.exitCode, 0) << mpi.err;
  EXPECT_EQ(testing::slurp(dir / "mpi" / "part_irradiance.csv"), expected);
}

// Elevations 30° and 90° × azimuths −45° and 45°. The bezel (a 20 × 20 × 5 mm box) takes
// Eₙ × its area seen along the light, A⊥ = 400 sin(el) + 100 cos(el)(|sin az| + |cos az|) mm²,
// and its shadow (all on the black plate at these positions) takes as much from the plate:
// the plate absorbs Eₙ (A sin(el) − A⊥).
TEST(PartIrradianceRun, SunSweepTabulatesEveryPosition) {
  const auto dir = testing::testDir("sun_sweep_run");
  const std::string scene =
      testing::writeText(dir / "scene.yaml", sixteenPasses(kScene, 20000) +
                                                 "sun_sweep: {elevation_deg: [30, 90], azimuth_deg: [-45, 45], "
                                                 "axis: [0, -1, 0], up: [0, 0, 1]}\n");
  const auto r = testing::runLampyris("sun-sweep " + scene + " --out " + (dir / "out").string(), dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::string csv = testing::slurp(dir / "out" / "sun_sweep.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "elevation_deg,azimuth_deg,part,absorbed_w,peak_w_m2,peak_x_mm,peak_y_mm,peak_z_mm,rel_noise");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 4 * 3);
  const YAML::Node json = YAML::LoadFile((dir / "out" / "sun_sweep.json").string());
  ASSERT_EQ(json["points"].size(), 4u);
  // Each figure within t·σ, σ from the spread of the position's 16 passes of 2·10⁴ photons (the
  // plate's about 1 %, the bezel's about 5 %: this checks the sweep's geometry, not per cents;
  // WritesTheTableAndItsFigures checks the figures closer) (Student t, 15 dof,
  // family-wise false alarm 1e-3 over the 8 figures), plus 1e-3·w for the grey housing's light
  // on the bezel's sides (≤ 3e-4 of the bezel's, as in WritesTheTableAndItsFigures; the shadow
  // falls on the black plate whole at these positions, so the plate's figure is exact). The
  // efficacy is the app's (checked there against the independent integral).
  const double t = familyThreshold(8, 15), deg = std::numbers::pi / 180;
  for (const auto& p : json["points"]) {
    const double en = 100000 * p["part_irradiance"]["watts_per_lumen"]["sun"].as<double>();  // W/m²
    EXPECT_EQ(p["part_irradiance"]["passes"].as<long>(), 16) << p["folder"];
    const double el = p["elevation_deg"].as<double>() * deg, az = p["azimuth_deg"].as<double>() * deg;
    const double seenMm2 = 400 * std::sin(el) + 100 * std::cos(el) * (std::abs(std::sin(az)) + std::abs(std::cos(az)));
    const YAML::Node plate = p["part_irradiance"]["parts"][0], bezel = p["part_irradiance"]["parts"][2];
    const double plateW = en * (1e4 * std::sin(el) - seenMm2) * 1e-6, bezelW = en * seenMm2 * 1e-6;
    EXPECT_NEAR(plate["absorbed_w"].as<double>(), plateW, t * plate["absorbed_sigma_w"].as<double>() + 1e-3 * plateW)
        << p["folder"];
    EXPECT_NEAR(bezel["absorbed_w"].as<double>(), bezelW, t * bezel["absorbed_sigma_w"].as<double>() + 1e-3 * bezelW)
        << p["folder"];
    EXPECT_TRUE(fs::exists(dir / "out" / p["folder"].as<std::string>() / "part_irradiance.csv"));
  }
  EXPECT_TRUE(fs::exists(dir / "out" / "sun_sweep_phantom.csv"));
}

namespace {

const std::string kSweep = "sun_sweep: {elevation_deg: [30], azimuth_deg: [0], axis: [0, -1, 0], up: [0, 0, 1]}\n";

const testing::BadInputCase kCases[] = {
    {"pattern_matches_nothing", "\"Bezel\"]", "\"Bezzel\"]", "pattern 'Bezzel' matching no part", 13},
    {"parts_not_a_list", "parts: [\"Housing*\", \"Bezel\"]", "parts: 3", "parts", 13},
    {"parts_empty", "parts: [\"Housing*\", \"Bezel\"]", "parts: []", "empty 'parts' list", 13},
    {"patch_negative", "patch_mm: 5", "patch_mm: -1", "patch size in (0, 10000] mm", 14},
    {"patch_not_a_number", "patch_mm: 5", "patch_mm: big", "patch_mm", 14},
    {"unknown_key", "patch_mm: 5", "patch_mm: 5\n    patch: 3", "unknown key 'patch'", 15},
    {"part_irradiance_not_a_map", "  part_irradiance:\n    parts: [\"Housing*\", \"Bezel\"]\n    patch_mm: 5\n",
     "  part_irradiance: [Bezel]\n", "part_irradiance", 12},
    {"sweep_elevation_range", "elevation_deg: [30]", "elevation_deg: [95]", "expected 0° … 90°", 16},
    {"sweep_azimuth_not_a_list", "azimuth_deg: [0]", "azimuth_deg: 0", "not a list of 1–1000 angles", 16},
    {"sweep_missing_azimuth", "azimuth_deg: [0], ", "", "missing key 'azimuth_deg'", 16},
    {"sweep_unknown_source", "{elevation_deg", "{source: moon, elevation_deg", "source 'moon'", 16},
    {"sweep_no_axis", ", axis: [0, -1, 0], up: [0, 0, 1]", "", "missing 'axis' and 'up'", 16},
    {"sweep_unknown_key", "up: [0, 0, 1]}", "up: [0, 0, 1], north: [0, 1, 0]}", "unknown key 'north'", 16},
};

}  // namespace

class BadPartIrradianceInput : public ::testing::TestWithParam<testing::BadInputCase> {};

// Through sun-sweep, which reads both blocks before it runs anything: no output folder at all.
TEST_P(BadPartIrradianceInput, ExitsTwoWithOneLineAndNoOutput) {
  testing::expectBadInput("sun-sweep", kScene + kSweep, GetParam(),
                          testing::testDir(std::string("bad_part_irradiance_") + GetParam().name), {""});
}

INSTANTIATE_TEST_SUITE_P(Cases, BadPartIrradianceInput, ::testing::ValuesIn(kCases),
                         [](const auto& param) { return std::string(param.param.name); });

}  // namespace lampyris
