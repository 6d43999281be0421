// A scene with a far field and receivers through `lampyris run`: one photon pass per pass feeds
// both (ForwardAndReceiversEstimate). Both draw from the forward stream, so the far field's
// intensity.csv is bit for bit the one of the same scene without receivers, and the receivers'
// and part irradiance's files the ones of the same scene without a far field, at the same
// passes; and a joint run stopped early resumes to the same files.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "cli.h"
#include "test_dir.h"

namespace lampyris {
namespace {

namespace fs = std::filesystem;

const std::string kHead = R"(version: 1
materials:
  grey: {type: lambert, reflectance: 0.5}
geometry:
  - {name: plate, shape: {type: rectangle, center: [0, 0, 0], normal: [0, 0.5, 0.866025403784], up: [0, 1, 0],
     size: [800, 800]}, material: grey}
sources:
  - {name: led, position: [0, 0, 500], axis: [0, 0, -1], flux_lm: 1000, distribution: lambertian,
     spectrum: {peak_nm: 555, fwhm_nm: 20}}
trace: {photons_per_pass: 20000, min_passes: 2, max_passes: 4, seed: 3}
detectors:
)";
const std::string kFarField =
    "  intensity: {axis: [0, 1, 0], up: [0, 0, 1], right: [1, 0, 0], h_deg: [-175, 175, 10], v_deg: [-85, 85, 10]}\n";
const std::string kReceivers =
    "  illuminance:\n"
    "    - {name: floor, rectangle: {center: [0, 0, 200], normal: [0, 0, 1], up: [0, 1, 0], size: [600, 600]},"
    " pixels: [6, 6], method: photons}\n"
    "  part_irradiance: {parts: [plate], patch_mm: 100}\n";

// Runs kHead + detectors to the pass limit (no noise target), with `extra` options.
fs::path runScene(const fs::path& dir, const std::string& name, const std::string& detectors,
                  const std::string& extra = "") {
  const std::string scene = testing::writeText(dir / (name + ".yaml"), kHead + detectors);
  const auto r =
      testing::runLampyris("run " + scene + " --target-noise 0" + extra + " --out " + (dir / name).string(), dir);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  return dir / name;
}

TEST(ForwardAndReceiversRun, OnePhotonPassGivesTheFilesOfEachAlone) {
  const auto dir = testing::testDir("forward_and_receivers_run");
  const fs::path both = runScene(dir, "both", kFarField + kReceivers);
  const fs::path far = runScene(dir, "far", kFarField);
  const fs::path lit = runScene(dir, "lit", kReceivers);
  EXPECT_EQ(testing::slurp(both / "intensity.csv"), testing::slurp(far / "intensity.csv"));
  EXPECT_EQ(testing::slurp(both / "illuminance_floor.csv"), testing::slurp(lit / "illuminance_floor.csv"));
  EXPECT_EQ(testing::slurp(both / "part_irradiance.csv"), testing::slurp(lit / "part_irradiance.csv"));
  const YAML::Node run = YAML::LoadFile((both / "run.json").string());
  EXPECT_EQ(run["passes"].as<long>(), 4);
  EXPECT_EQ(run["photons"].as<long>(), 4 * 20000) << "the photons of one pass per pass, not two";
  EXPECT_EQ(run["illuminance_stage"]["passes"].as<long>(), 4);
  // The joint run walks each photon once: its segments are the far field's alone.
  const YAML::Node alone = YAML::LoadFile((far / "run.json").string());
  EXPECT_EQ(run["segments_per_rank"][0].as<long>(), alone["segments_per_rank"][0].as<long>());
}

TEST(ForwardAndReceiversRun, AStoppedJointRunResumesToTheSameFiles) {
  const auto dir = testing::testDir("forward_and_receivers_resume");
  const fs::path whole = runScene(dir, "whole", kFarField + kReceivers);
  const std::string scene = testing::writeText(dir / "cut.yaml", kHead + kFarField + kReceivers);
  const fs::path cut = dir / "cut";
  const auto first = testing::runLampyris("run " + scene + " --target-noise 0.5 --out " + cut.string(), dir);
  ASSERT_EQ(first.exitCode, 0) << first.err;
  EXPECT_LT(YAML::LoadFile((cut / "run.json").string())["passes"].as<long>(), 4) << "stopped by the loose target";
  const auto resumed = testing::runLampyris("run " + scene + " --target-noise 0 --resume --out " + cut.string(), dir);
  ASSERT_EQ(resumed.exitCode, 0) << resumed.err;
  const YAML::Node run = YAML::LoadFile((cut / "run.json").string());
  EXPECT_EQ(run["passes"].as<long>(), 4);
  EXPECT_GT(run["resumed_from_pass"].as<long>(), 0);
  EXPECT_EQ(run["illuminance_stage"]["passes"].as<long>(), 4);
  for (const char* file : {"intensity.csv", "illuminance_floor.csv", "part_irradiance.csv"})
    EXPECT_EQ(testing::slurp(cut / file), testing::slurp(whole / file)) << file;
}

}  // namespace
}  // namespace lampyris
