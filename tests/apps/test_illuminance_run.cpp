// Illuminance receivers and the sun through `lampyris run`: the maps' files with their header
// and units, the figures in run.json (uniformity = min/mean), a run resumed from its checkpoint
// and one under mpirun ending bit-identical to one uninterrupted process (photon binning and a
// bidirectional receiver), `auto`'s choice of method, and every new key's bad input refused with
// exit 2 and one line naming the file and line.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "bad_input.h"
#include "ceiling_lit.h"
#include "cli.h"
#include "png_read.h"
#include "test_dir.h"

namespace lampyris {

namespace {

namespace fs = std::filesystem;

const std::string kScene = R"(version: 1
sources:
  - {name: led, position: [0, 0, 500], axis: [0, 0, -1], flux_lm: 1000, distribution: lambertian,
     spectrum: {peak_nm: 555, fwhm_nm: 20}}
detectors:
  illuminance:
    - name: floor
      rectangle: {center: [0, 0, 0], normal: [0, 0, 1], up: [0, 1, 0], size: [1000, 800]}
      pixels: [10, 8]
trace: {photons_per_pass: 20000, min_passes: 2, max_passes: 6, seed: 5}
)";

// The desk lit only through a white ceiling (ceiling_lit.h), with `method`; `above`, between the
// LED and the ceiling facing down, lit only directly.
std::string ceilingScene(const std::string& method) {
  return testing::ceilingLitScene(
      testing::deskReceiver(method) +
          "    - {name: above, rectangle: {center: [0, 0, 1600], normal: [0, 0, -1], up: [0, 1, 0], size: [400, 400]},"
          " pixels: [2, 2]}\n",
      "{peak_nm: 555, fwhm_nm: 20}", "photons_per_pass: 20000, min_passes: 2, max_passes: 6, seed: 5");
}

// Stopped early by a loose noise target, then resumed to the pass limit: `csv` the same as one
// run straight to the limit, bit for bit; and the same again from two MPI ranks.
void expectResumeAndMpiBitIdentical(const std::string& name, const std::string& sceneText, const std::string& csv) {
  const auto dir = testing::testDir(name);
  const std::string scene = testing::writeText(dir / "scene.yaml", sceneText);
  const auto whole = testing::runLampyris("run " + scene + " --target-noise 0 --out " + (dir / "whole").string(), dir);
  ASSERT_EQ(whole.exitCode, 0) << whole.err;
  const std::string expected = testing::slurp(dir / "whole" / csv);
  const auto cut = dir / "cut";
  ASSERT_EQ(testing::runLampyris("run " + scene + " --target-noise 0.5 --out " + cut.string(), dir).exitCode, 0);
  const long firstPasses = YAML::LoadFile((cut / "run.json").string())["illuminance_stage"]["passes"].as<long>();
  EXPECT_LT(firstPasses, 6);
  const auto resumed = testing::runLampyris("run " + scene + " --target-noise 0 --resume --out " + cut.string(), dir);
  ASSERT_EQ(resumed.exitCode, 0) << resumed.err;
  const YAML::Node stage = YAML::LoadFile((cut / "run.json").string())["illuminance_stage"];
  EXPECT_EQ(stage["resumed_from_pass"].as<long>(), firstPasses);
  EXPECT_EQ(stage["passes"].as<long>(), 6);
  EXPECT_EQ(testing::slurp(cut / csv), expected);
  if (!testing::builtWithMpi()) GTEST_SKIP() << "built without MPI: the mpirun half not run";
  const auto mpi = testing::runLampyrisUnderMpi(
      2, "run " + scene + " --target-noise 0 --threads 1 --out " + (dir / "mpi").string(), dir);
  ASSERT_EQ(mpi.exitCode, 0) << mpi.err;
  EXPECT_EQ(testing::slurp(dir / "mpi" / csv), expected);
}

// run.json's plan notes that mention `receiver`.
std::string notesOn(const YAML::Node& run, const std::string& receiver) {
  std::string out;
  for (const auto& note : run["plan"]["notes"])
    if (note.as<std::string>().find("receiver '" + receiver + "'") != std::string::npos)
      out += note.as<std::string>() + "\n";
  return out;
}

}  // namespace

TEST(IlluminanceRun, WritesTheMapAndItsFigures) {
  const auto dir = testing::testDir("illuminance_run");
  const std::string scene = testing::writeText(dir / "scene.yaml", kScene);
  const auto r = testing::runLampyris("run " + scene + " --out " + (dir / "out").string(), dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("floor: mean"), std::string::npos) << r.out;
  const std::string csv = testing::slurp(dir / "out" / "illuminance_floor.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "u_mm,v_mm,illuminance_lx,rel_noise,ci95_low_lx,ci95_high_lx");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 80);
  EXPECT_EQ(csv.substr(csv.find('\n') + 1, 9), "-450,350,") << "first row: the top-left cell's centre";
  EXPECT_TRUE(fs::exists(dir / "out" / "illuminance_floor.exr"));
  // The PNG: the 10 × 8 map enlarged to at least 360 screen pixels on its short side, each cell
  // a square of one colour, the brightest (central) cells another colour than the dark corners.
  const testing::PngImage png = testing::readPng(dir / "out" / "illuminance_floor.png");
  const int k = png.width / 10;
  ASSERT_GE(8 * k, 360) << png.width << " × " << png.height;
  EXPECT_EQ(png.at(5 * k, 4 * k), png.at(5 * k + k - 1, 4 * k + k - 1)) << "one cell, one colour";
  EXPECT_NE(png.at(5 * k, 4 * k), png.at(0, 0)) << "the lit centre against a corner";
  const YAML::Node run = YAML::LoadFile((dir / "out" / "run.json").string());
  const YAML::Node m = run["illuminance"][0];
  ASSERT_TRUE(m.IsMap());
  EXPECT_EQ(m["name"].as<std::string>(), "floor");
  const double mean = m["mean_lx"].as<double>(), lo = m["min_lx"].as<double>(), hi = m["max_lx"].as<double>();
  EXPECT_NEAR(m["uniformity_min_mean"].as<double>(), lo / mean, 1e-9);
  EXPECT_LT(lo, mean);
  // At the centre E = I₀/h² = (1000/π)/0.25 lx; every cell is below it, the corners far below.
  EXPECT_LT(hi, 1000 / M_PI / 0.25);
  EXPECT_GT(hi, 0.9 * 1000 / M_PI / 0.25);
  EXPECT_EQ(run["illuminance_stage"]["passes"].as<long>(), m["passes"].as<long>());
}

// The sun alone over a receiver facing it, binned: the plan names its photon disk, the map is Eₙ
// within 5 of its reported standard errors (bidirectionally: test_sun.cpp).
TEST(IlluminanceRun, SunOverAReceiver) {
  const auto dir = testing::testDir("illuminance_sun");
  const std::string scene = testing::writeText(dir / "scene.yaml", R"(version: 1
sources:
  - {name: sun, type: sun, direction: [0, 0, -1], illuminance_lx: 50000}
detectors:
  illuminance:
    - {name: plate, rectangle: {center: [0, 0, 0], normal: [0, 0, 1], up: [0, 1, 0], size: [100, 100]}, pixels: [1, 1],
       method: photons}
trace: {photons_per_pass: 20000, min_passes: 2, max_passes: 8, seed: 5}
)");
  const auto r = testing::runLampyris("run " + scene + " --out " + (dir / "out").string(), dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const YAML::Node run = YAML::LoadFile((dir / "out" / "run.json").string());
  bool named = false;
  for (const auto& note : run["plan"]["notes"])
    named = named || note.as<std::string>().find("the sun, 50000 lx") != std::string::npos;
  EXPECT_TRUE(named) << "the plan names the sun";
  const std::string csv = testing::slurp(dir / "out" / "illuminance_plate.csv");
  const std::string row = csv.substr(csv.find('\n') + 1);
  const double lx = std::stod(row.substr(row.find(',', row.find(',') + 1) + 1));
  const double rel = std::stod(row.substr(row.rfind(',') + 1));
  EXPECT_NEAR(lx, 50000, 5 * rel * lx);
}

TEST(IlluminanceRun, ResumesAndRunsUnderMpiBitIdentical) {
  const std::string photons = testing::replaceOnce(kScene, "pixels: [10, 8]", "pixels: [10, 8]\n      method: photons");
  expectResumeAndMpiBitIdentical("illuminance_resume", photons, "illuminance_floor.csv");
}

TEST(IlluminanceRun, BidirectionalReceiverResumesAndRunsUnderMpiBitIdentical) {
  expectResumeAndMpiBitIdentical("illuminance_bidir_resume", ceilingScene("bidirectional"), "illuminance_desk.csv");
}

// `auto` takes the receivers lit through the diffuse ceiling and directly bidirectionally, one lit
// through a mirror alone by photon binning, and says why in the plan; the maps say how they were
// computed.
TEST(IlluminanceRun, AutoChoosesTheMethodByHowTheLightArrives) {
  const auto dir = testing::testDir("illuminance_auto");
  const std::string scene = testing::writeText(dir / "scene.yaml", ceilingScene("auto"));
  const auto r = testing::runLampyris("run " + scene + " --out " + (dir / "out").string(), dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const YAML::Node run = YAML::LoadFile((dir / "out" / "run.json").string());
  EXPECT_EQ(run["illuminance"][0]["method"].as<std::string>(), "bidirectional");
  EXPECT_EQ(run["illuminance"][1]["method"].as<std::string>(), "bidirectional");
  EXPECT_NE(notesOn(run, "desk")
                .find("bidirectional (auto: of a pilot of 20000 photons, 100 % of its flux arrived "
                      "after a diffuse event"),
            std::string::npos)
      << notesOn(run, "desk");
  EXPECT_NE(notesOn(run, "above")
                .find("bidirectional (auto: of a pilot of 20000 photons, 0 % of its flux arrived "
                      "after a diffuse event, 100 % directly"),
            std::string::npos)
      << notesOn(run, "above");
  EXPECT_NE(r.out.find("desk: mean"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(bidirectional)"), std::string::npos) << r.out;
  // The LED over a mirror, the receiver between them facing the mirror: its light comes through
  // the mirror alone.
  const std::string mirrored = testing::writeText(dir / "mirror.yaml", R"(version: 1
materials:
  mirror: {type: mirror, reflectance: 0.9}
geometry:
  - {name: mirror, shape: {type: rectangle, center: [0, 0, 0], normal: [0, 0, 1], up: [0, 1, 0], size: [2000, 2000]},
     material: mirror}
sources:
  - {name: led, position: [0, 0, 500], axis: [0, 0, -1], flux_lm: 1000, distribution: lambertian,
     spectrum: {peak_nm: 555, fwhm_nm: 20}}
detectors:
  illuminance:
    - {name: over_mirror, rectangle: {center: [0, 0, 250], normal: [0, 0, -1], up: [0, 1, 0], size: [400, 400]},
       pixels: [4, 4]}
trace: {photons_per_pass: 20000, min_passes: 2, max_passes: 4, seed: 5}
)");
  ASSERT_EQ(testing::runLampyris("run " + mirrored + " --out " + (dir / "mirror").string(), dir).exitCode, 0);
  const YAML::Node viaMirror = YAML::LoadFile((dir / "mirror" / "run.json").string());
  EXPECT_EQ(viaMirror["illuminance"][0]["method"].as<std::string>(), "photons");
  EXPECT_NE(notesOn(viaMirror, "over_mirror").find("100 % through specular surfaces only"), std::string::npos)
      << notesOn(viaMirror, "over_mirror");
}

namespace {

const std::string kSun =
    R"(  - {name: sun, type: sun, direction: [0, 0.5, -1], illuminance_lx: 100000, angular_diameter_deg: 0.53}
)";

const testing::BadInputCase kCases[] = {
    {"receiver_unknown_key", "pixels: [10, 8]", "pixels: [10, 8]\n      cells: 3", "unknown key 'cells'", 11},
    {"receiver_zero_normal", "normal: [0, 0, 1]", "normal: [0, 0, 0]", "zero normal", 9},
    {"receiver_up_along_normal", "up: [0, 1, 0]", "up: [0, 0, 2]", "along the normal", 9},
    {"receiver_negative_size", "size: [1000, 800]", "size: [1000, -800]", "size that is not positive", 9},
    {"receiver_zero_pixels", "pixels: [10, 8]", "pixels: [0, 8]", "whole numbers in 1–4096", 10},
    {"receiver_fractional_pixels", "pixels: [10, 8]", "pixels: [10, 8.5]", "whole numbers in 1–4096", 10},
    {"receiver_missing_rectangle",
     "      rectangle: {center: [0, 0, 0], normal: [0, 0, 1], up: [0, 1, 0], size: [1000, 800]}\n", "",
     "missing key 'rectangle'", 8},
    {"receiver_bad_name", "name: floor", "name: a/b", "usable in a file name", 8},
    {"receiver_duplicate_name", "      pixels: [10, 8]\n",
     "      pixels: [10, 8]\n    - {name: floor, rectangle: {center: [0, 0, 1], normal: [0, 0, 1], up: [0, 1, 0], "
     "size: [1, 1]}, pixels: [1, 1]}\n",
     "second receiver named 'floor'", 11},
    {"illuminance_not_a_list",
     "    - name: floor\n      rectangle: {center: [0, 0, 0], normal: [0, 0, 1], up: [0, 1, 0], size: [1000, 800]}\n"
     "      pixels: [10, 8]\n",
     "    name: floor\n", "not a non-empty list", 8},
    {"sun_zero_direction", "direction: [0, 0.5, -1]", "direction: [0, 0, 0]", "zero direction", 5},
    {"sun_negative_illuminance", "illuminance_lx: 100000", "illuminance_lx: -1", "positive illuminance", 5},
    {"sun_angular_diameter", "angular_diameter_deg: 0.53", "angular_diameter_deg: 30", "(0, 10]", 5},
    {"sun_unknown_key", "angular_diameter_deg: 0.53", "angular_diameter: 0.53", "unknown key 'angular_diameter'", 5},
    {"sun_led_key", "angular_diameter_deg: 0.53", "flux_lm: 5", "unknown key 'flux_lm'", 5},
    {"receiver_unknown_method", "pixels: [10, 8]", "pixels: [10, 8]\n      method: sideways",
     "found method 'sideways', expected auto, photons or bidirectional", 11},
    {"receiver_method_case", "pixels: [10, 8]", "pixels: [10, 8]\n      method: Bidirectional",
     "found method 'Bidirectional', expected auto, photons or bidirectional", 11},
    {"receiver_method_not_text", "pixels: [10, 8]", "pixels: [10, 8]\n      method: [photons]",
     "found a list for 'method', expected text", 11},
};

}  // namespace

class BadIlluminanceInput : public ::testing::TestWithParam<testing::BadInputCase> {};

TEST_P(BadIlluminanceInput, ExitsTwoWithOneLineAndNoOutput) {
  const std::string withSun = testing::replaceOnce(kScene, "     spectrum: {peak_nm: 555, fwhm_nm: 20}}\n",
                                                   "     spectrum: {peak_nm: 555, fwhm_nm: 20}}\n" + kSun);
  testing::expectBadInput("run", withSun, GetParam(),
                          testing::testDir(std::string("bad_illuminance_") + GetParam().name),
                          {"run.json", "illuminance_floor.csv"});
}

INSTANTIATE_TEST_SUITE_P(Cases, BadIlluminanceInput, ::testing::ValuesIn(kCases),
                         [](const auto& param) { return std::string(param.param.name); });

}  // namespace lampyris
