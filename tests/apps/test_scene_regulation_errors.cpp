// A scene's regulation that the tables refuse (an unknown category, a function without its
// category): `evaluate` exits 2 with one line naming the regulation file and the scene's own
// `regulation:` line, so the user knows which line of which file to change.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "cli.h"
#include "test_dir.h"

namespace lampyris {
namespace {

const std::string kScene = R"(version: 1
sources:
  - {name: led, position: [0, 0, 0], axis: [0, -1, 0], up: [0, 0, 1], flux_lm: 200, distribution: lambertian,
     spectrum: {peak_nm: 625, fwhm_nm: 18}}
detectors:
  intensity: {axis: [0, -1, 0], up: [0, 0, 1], right: [1, 0, 0], h_deg: [-20, 20, 5], v_deg: [-10, 10, 5]}
trace: {photons_per_pass: 20000, min_passes: 2, max_passes: 2}
)";

void expectSceneLineNamed(const std::string& name, const std::string& regulation, const std::string& problem) {
  const auto dir = testing::testDir(name);
  const std::string scene = testing::writeText(dir / "scene.yaml", kScene + regulation);
  const auto r = testing::runLampyris("evaluate " + scene + " --out " + (dir / "out").string(), dir);
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(scene + ":8: regulation: "), std::string::npos) << r.err;  // the regulation: line
  EXPECT_NE(r.err.find(problem), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "report.json"));
}

TEST(SceneRegulationErrors, AnUnknownCategoryNamesTheScenesLine) {
  expectSceneLineNamed("scene_regulation_unknown_category",
                       "regulation: {standard: UN-R148, function: stop, category: S9, color: red}\n",
                       "found no category 'S9' for UN-R148 stop");
}

TEST(SceneRegulationErrors, AMissingCategoryNamesTheScenesLine) {
  expectSceneLineNamed("scene_regulation_no_category", "regulation: {standard: SAE-J585, function: tail}\n",
                       "found no category for SAE-J585 tail, expected one of 1, 2, 3");
}

}  // namespace
}  // namespace lampyris
