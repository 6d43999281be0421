// Stray-light path classes through `lampyris run`: run.json lists, under an illuminance receiver
// and the far field, the classes named by their parts with flux, noise and share, adding up to
// the detector's flux;
// an image lists its light by class the same way, as mean luminance over the image;
// a run stopped early and resumed from its checkpoints, and one under mpirun, list the same
// classes with the same figures, bit for bit, as one uninterrupted process; a bad path_classes
// setting ends the run with exit 2 and one line naming it.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "bad_input.h"
#include "cli.h"
#include "test_dir.h"

namespace lampyris {

namespace {

// Sunlight at 60° on a glass slab over a receiver (tests/trace/test_path_classes.cpp has the
// physics); a black plate beside it scatters nothing back.
const std::string kScene = R"(version: 1
materials:
  glass: {type: dielectric, ior: 1.5}
geometry:
  - {name: Slab, shape: {type: box, min: [-100, -100, -10], max: [100, 100, 0]}, material: glass}
sources:
  - {name: sun, type: sun, direction: [0.866025403784, 0, -0.5], illuminance_lx: 100000,
     angular_diameter_deg: 0.01, spectrum: {peak_nm: 555, fwhm_nm: 20}}
detectors:
  intensity: {axis: [0.866025403784, 0, -0.5], up: [0, 1, 0], h_deg: [-3, 3, 1], v_deg: [-3, 3, 1]}
  illuminance:
    - name: under
      rectangle: {center: [0, 0, -15], normal: [0, 0, 1], up: [0, 1, 0], size: [150, 150]}
      pixels: [3, 3]
trace: {photons_per_pass: 20000, min_passes: 2, max_passes: 6, seed: 5, path_classes: {top: 3}}
)";

// The far field's and the receiver's path classes in run.json, as text (every figure, bit for
// bit as written).
std::string pathClassesOf(const std::filesystem::path& out) {
  const YAML::Node run = YAML::LoadFile((out / "run.json").string());
  YAML::Emitter e;
  e << run["intensity"]["path_classes"] << run["illuminance"][0]["path_classes"];
  return e.c_str();
}

// The slab over a white plate seen from above (tests/trace/test_image_path_classes.cpp has the
// physics), as an image only.
const std::string kImageScene = R"(version: 1
materials:
  glass: {type: dielectric, ior: 1.5}
  white: {type: lambert, reflectance: 0.8}
geometry:
  - {name: Slab, shape: {type: box, min: [-100, -100, -10], max: [100, 100, 0]}, material: glass}
  - {name: Plate, shape: {type: box, min: [-75, -75, -16], max: [75, 75, -15]}, material: white}
sources:
  - {name: sun, type: sun, direction: [0.866025403784, 0, -0.5], illuminance_lx: 100000,
     angular_diameter_deg: 0.01, spectrum: {peak_nm: 555, fwhm_nm: 20}}
detectors:
  intensity: {axis: [0, 0, 1], up: [0, 1, 0], right: [1, 0, 0], h_deg: [-1, 1, 1], v_deg: [-1, 1, 1]}
  images:
    - {name: top, view: {h_deg: 0, v_deg: 0}, center: [0, 0, -15], pixels: [16, 16], pixel_mm: 3.75}
trace: {photons_per_pass: 20000, samples_per_pixel: 4, min_passes: 2, max_passes: 6, seed: 5,
        path_classes: {top: 3}}
)";

std::string imagePathClassesOf(const std::filesystem::path& out) {
  const YAML::Node run = YAML::LoadFile((out / "run.json").string());
  YAML::Emitter e;
  e << run["images"][0]["path_classes"];
  return e.c_str();
}

}  // namespace

TEST(PathClassesRun, RunJsonNamesTheClassesWithFluxNoiseAndShare) {
  const auto dir = testing::testDir("path_classes_run");
  const std::string scene = testing::writeText(dir / "scene.yaml", kScene);
  const auto r = testing::runLampyris("run " + scene + " --target-noise 0 --out " + (dir / "out").string(), dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const YAML::Node m = YAML::LoadFile((dir / "out" / "run.json").string())["illuminance"][0];
  const YAML::Node p = m["path_classes"];
  ASSERT_TRUE(p.IsMap());
  EXPECT_EQ(p["passes"].as<long>(), 6);
  EXPECT_EQ(p["max_visits"].as<int>(), 6);
  ASSERT_EQ(p["top"].size(), 3u);
  EXPECT_EQ(p["top"][0]["path"].as<std::string>(), "Slab");
  EXPECT_EQ(p["top"][1]["path"].as<std::string>(), "Slab [T R R T]");
  EXPECT_EQ(p["top"][1]["parts"][0].as<std::string>(), "Slab");
  EXPECT_EQ(p["top"][1]["events"][0].as<std::string>(), "T R R T");
  const double total = p["total_lm"].as<double>();
  EXPECT_NEAR(total, m["flux_lm"].as<double>(), 1e-9 * total);
  double sum = p["other_lm"].as<double>(), shares = p["other_share"].as<double>();
  for (const auto& c : p["top"]) {
    sum += c["flux_lm"].as<double>();
    shares += c["share"].as<double>();
    EXPECT_NEAR(c["rel_noise"].as<double>(), c["flux_sigma_lm"].as<double>() / c["flux_lm"].as<double>(), 1e-9);
  }
  EXPECT_NEAR(sum, total, 1e-9 * total);
  EXPECT_NEAR(shares, 1, 1e-9);
  // The ghost lands further along +x (by 2·10 mm·tan θₜ) than the direct light.
  const double shift = p["top"][1]["centroid_u_mm"].as<double>() - p["top"][0]["centroid_u_mm"].as<double>();
  EXPECT_GT(shift, 0);
  // The far field: its classes add up to the light in the grid, with no receiver figures.
  const YAML::Node run = YAML::LoadFile((dir / "out" / "run.json").string());
  const YAML::Node f = run["intensity"]["path_classes"];
  ASSERT_TRUE(f.IsMap());
  const double perPass = run["energy_lm_per_pass"]["escaped_into_grid"].as<double>();
  EXPECT_NEAR(f["total_lm"].as<double>(), perPass, 1e-9 * perPass);
  EXPECT_FALSE(f["top"][0]["centroid_u_mm"].IsDefined());
}

TEST(PathClassesRun, ResumeAndMpiGiveTheSameClassesBitForBit) {
  const auto dir = testing::testDir("path_classes_resume");
  const std::string scene = testing::writeText(dir / "scene.yaml", kScene);
  const auto whole = testing::runLampyris("run " + scene + " --target-noise 0 --out " + (dir / "whole").string(), dir);
  ASSERT_EQ(whole.exitCode, 0) << whole.err;
  const std::string expected = pathClassesOf(dir / "whole");
  const auto cut = dir / "cut";
  ASSERT_EQ(testing::runLampyris("run " + scene + " --target-noise 0.9 --out " + cut.string(), dir).exitCode, 0);
  const YAML::Node first = YAML::LoadFile((cut / "run.json").string());
  EXPECT_LT(first["illuminance_stage"]["passes"].as<long>(), 6);
  EXPECT_LT(first["passes"].as<long>(), 6);
  ASSERT_TRUE(std::filesystem::exists(cut / "checkpoint_paths_illuminance.lampyris"));
  ASSERT_TRUE(std::filesystem::exists(cut / "checkpoint_paths_far_field.lampyris"));
  const auto resumed = testing::runLampyris("run " + scene + " --target-noise 0 --resume --out " + cut.string(), dir);
  ASSERT_EQ(resumed.exitCode, 0) << resumed.err;
  EXPECT_EQ(pathClassesOf(cut), expected);
  if (!testing::builtWithMpi()) GTEST_SKIP() << "built without MPI: the mpirun half not run";
  const auto mpi = testing::runLampyrisUnderMpi(
      2, "run " + scene + " --target-noise 0 --threads 1 --out " + (dir / "mpi").string(), dir);
  ASSERT_EQ(mpi.exitCode, 0) << mpi.err;
  EXPECT_EQ(pathClassesOf(dir / "mpi"), expected);
}

TEST(PathClassesRun, AnImageListsItsLightByClassAndResumesBitForBit) {
  const auto dir = testing::testDir("path_classes_image");
  const std::string scene = testing::writeText(dir / "scene.yaml", kImageScene);
  const auto whole = testing::runLampyris("run " + scene + " --target-noise 0 --out " + (dir / "whole").string(), dir);
  ASSERT_EQ(whole.exitCode, 0) << whole.err;
  const YAML::Node img = YAML::LoadFile((dir / "whole" / "run.json").string())["images"][0];
  const YAML::Node p = img["path_classes"];
  ASSERT_TRUE(p.IsMap());
  EXPECT_EQ(p["passes"].as<long>(), img["passes"].as<long>());
  ASSERT_EQ(p["top"].size(), 3u);
  EXPECT_EQ(p["top"][0]["path"].as<std::string>(), "Slab → Plate → Slab");
  const double total = p["total_mean_luminance_cd_m2"].as<double>();
  double sum = p["other_mean_luminance_cd_m2"].as<double>();
  for (const auto& c : p["top"]) {
    sum += c["mean_luminance_cd_m2"].as<double>();
    // I = L̄·N·A_pixel, each figure as run.json writes it (10 significant digits).
    EXPECT_NEAR(c["intensity_cd"].as<double>() / c["mean_luminance_cd_m2"].as<double>(), 256 * 3.75e-3 * 3.75e-3,
                1e-8 * 256 * 3.75e-3 * 3.75e-3);
    EXPECT_TRUE(c["centroid_x_px"].IsDefined());
  }
  EXPECT_NEAR(sum, total, 1e-9 * total);
  // The image's intensity is the sum of its classes' (an orthographic image: I = Σ L·A).
  EXPECT_NEAR(total * 256 * 3.75e-3 * 3.75e-3, img["intensity_cd"].as<double>(),
              1e-9 * img["intensity_cd"].as<double>());
  const std::string expected = imagePathClassesOf(dir / "whole");
  const auto cut = dir / "cut";
  ASSERT_EQ(testing::runLampyris("run " + scene + " --target-noise 0.9 --out " + cut.string(), dir).exitCode, 0);
  EXPECT_LT(YAML::LoadFile((cut / "run.json").string())["images"][0]["passes"].as<long>(), 6);
  ASSERT_TRUE(std::filesystem::exists(cut / "checkpoint_paths_image_top.lampyris"));
  const auto resumed = testing::runLampyris("run " + scene + " --target-noise 0 --resume --out " + cut.string(), dir);
  ASSERT_EQ(resumed.exitCode, 0) << resumed.err;
  EXPECT_EQ(imagePathClassesOf(cut), expected);
  if (!testing::builtWithMpi()) GTEST_SKIP() << "built without MPI: the mpirun half not run";
  const auto mpi = testing::runLampyrisUnderMpi(
      2, "run " + scene + " --target-noise 0 --threads 1 --out " + (dir / "mpi").string(), dir);
  ASSERT_EQ(mpi.exitCode, 0) << mpi.err;
  EXPECT_EQ(imagePathClassesOf(dir / "mpi"), expected);
}

const testing::BadInputCase kBadCases[] = {
    {"not_a_flag", "path_classes: {top: 3}", "path_classes: maybe", "expected true or false", 15},
    {"too_many_visits", "path_classes: {top: 3}", "path_classes: {max_visits: 40}",
     "found max_visits = 40, expected a whole number 1 … 12", 15},
    {"unknown_key", "path_classes: {top: 3}", "path_classes: {tops: 5}", "unknown key 'tops'", 15},
};

class BadPathClassesInput : public ::testing::TestWithParam<testing::BadInputCase> {};

TEST_P(BadPathClassesInput, ExitsTwoWithOneLineAndNoOutput) {
  testing::expectBadInput("run", kScene, GetParam(),
                          testing::testDir(std::string("bad_path_classes_") + GetParam().name),
                          {"run.json", "intensity.csv", "checkpoint_paths_illuminance.lampyris"});
}

INSTANTIATE_TEST_SUITE_P(Cases, BadPathClassesInput, ::testing::ValuesIn(kBadCases),
                         [](const auto& param) { return std::string(param.param.name); });

}  // namespace lampyris
