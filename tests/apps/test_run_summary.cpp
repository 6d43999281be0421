// What `lampyris run` prints on stdout: a far-field line only when the scene has a far field (a
// scene of receivers alone printed "0 passes, 0 photons, noise inf% at the brightest bins"),
// the receivers' line, and a line per image.
#include <gtest/gtest.h>

#include <string>

#include "cli.h"
#include "test_dir.h"

namespace lampyris {
namespace {

const std::string kHead = R"(version: 1
sources:
  - {name: led, position: [0, 0, 500], axis: [0, 0, -1], flux_lm: 1000, distribution: lambertian,
     spectrum: {peak_nm: 555, fwhm_nm: 20}}
trace: {photons_per_pass: 20000, min_passes: 2, max_passes: 2, seed: 5}
detectors:
  illuminance:
    - {name: floor, rectangle: {center: [0, 0, 0], normal: [0, 0, 1], up: [0, 1, 0], size: [1000, 800]}, pixels: [10, 8]}
)";

std::string runAndPrint(const std::string& name, const std::string& scene) {
  const auto dir = testing::testDir(name);
  const auto r = testing::runLampyris(
      "run " + testing::writeText(dir / "scene.yaml", scene) + " --out " + (dir / "out").string(), dir);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  return r.out;
}

TEST(RunSummary, ReceiversAloneHaveNoFarFieldLine) {
  const std::string out = runAndPrint("run_summary_receivers", kHead);
  EXPECT_EQ(out.find("brightest bins"), std::string::npos) << out;
  EXPECT_EQ(out.rfind("illuminance: 2 passes", 0), 0u) << out;
}

TEST(RunSummary, AnImageAloneHasItsLineAndNoFarFieldLine) {
  const std::string out = runAndPrint("run_summary_image", R"(version: 1
materials:
  white: {type: lambert, reflectance: 0.8}
geometry:
  - {name: floor, shape: {type: rectangle, center: [0, 0, 0], normal: [0, 0, 1], up: [0, 1, 0], size: [400, 400]},
     material: white}
sources:
  - {name: led, position: [0, 0, 100], axis: [0, 0, -1], flux_lm: 100, distribution: lambertian,
     spectrum: {peak_nm: 555, fwhm_nm: 20}}
trace: {photons_per_pass: 20000, min_passes: 2, max_passes: 2, seed: 5}
detectors:
  images:
    - {name: eye, position: [0, -300, 300], look_at: [0, 0, 0], fov_deg: 40, pixels: [16, 12]}
)");
  EXPECT_EQ(out.find("brightest bins"), std::string::npos) << out;
  EXPECT_EQ(out.rfind("image 'eye': 2 passes", 0), 0u) << out;
}

TEST(RunSummary, AFarFieldHasItsLine) {
  const std::string out = runAndPrint(
      "run_summary_far_field",
      kHead +
          "  intensity: {axis: [0, 0, -1], up: [0, 1, 0], right: [1, 0, 0], h_deg: [-85, 85, 10], v_deg: [-85, "
          "85, 10]}\n");
  EXPECT_EQ(out.rfind("2 passes, ", 0), 0u) << out;
  EXPECT_NE(out.find("at the brightest bins"), std::string::npos) << out;
  EXPECT_NE(out.find("\nilluminance: 2 passes"), std::string::npos) << out;
}

}  // namespace
}  // namespace lampyris
